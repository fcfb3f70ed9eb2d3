#pragma once
// Everything that defines one cloud's cellular automaton (Fan et al. 2014,
// section 2, after Nagel 1992 and Dobashi et al. 2000). See docs/clouds_simulation.md.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "modules/clouds/sim/grid.h"

namespace clouds {

enum class NeighbourRule {
  Dobashi,      // eq. 4
  DobashiWind,  // eq. 5
  Fan2014,      // eq. 6, the paper's simplified rule with upward convection
};
const char* ruleName(NeighbourRule rule);
// "dobashi", "dobashi_wind", "fan2014"; throws engine::InputError otherwise.
NeighbourRule parseRule(const std::string& name);

// An ellipsoid of the cloud's shape, in grid fractions (0..1 on each axis).
struct Ellipsoid {
  glm::vec3 center{0.5f};
  glm::vec3 radii{0.4f};

  bool operator==(const Ellipsoid&) const = default;
};

// Inside the shape the probabilities fall off from each ellipsoid's centre:
// seed = exp(-d) with d = sum((p - c)^2 / r^2) < 1 (the largest over the
// ellipsoids), p_hum = humidity * seed, p_act = activation * seed,
// p_ext = extinction * (1 - seed) * ramp, where the ramp grows from the
// ellipsoid's centre to its top by `extinctionTopBoost` (normalised to 1 at
// the top). Outside the shape all three are zero: nothing grows there.
struct Probabilities {
  double humidity = 0.1;
  double activation = 0.001;
  double extinction = 0.01;
  double extinctionTopBoost = 1.0;
};

// Paper (section 2.3): hum random 0/1, act random 0/1 but 0 where hum is 0.
// Dobashi style: hum = (r < humidity), act = hum and (r < activation).
struct InitialState {
  bool dobashiThresholds = false;
  double humidity = 0.5;
  double activation = 0.5;
};

// Optional height-dependent advection (Dobashi 2000): layer y moves downwind
// (+z) by whole cells at `cellsPerStep` (interpolated bottom to top, or one
// value per layer); cells that leave the grid are dropped, empty air enters.
struct Wind {
  bool enabled = false;
  double bottom = 0.0;
  double top = 0.2;
  std::vector<double> layers;  // overrides bottom/top when not empty

  // Per layer, 16.16 fixed-point cells per step (<= 1).
  std::vector<uint32_t> ratesFixed(uint32_t layerCount) const;
};

// A shape is evaluated at every voxel for each of its ellipsoids: 256 draw any cloud an artist means and keep a
// 256^3 start to seconds (10^5 ellipsoids took minutes).
inline constexpr std::size_t kMaxShapeEllipsoids = 256;

struct CaConfig {
  GridSize size;
  NeighbourRule rule = NeighbourRule::Fan2014;
  uint32_t extinctionDelay = 2;  // T_ext in steps (0: exactly eq. 8)
  uint32_t seed = 1;
  std::vector<Ellipsoid> shape = defaultShape();
  Probabilities probabilities;
  InitialState initial;
  Wind wind;

  // A cumulus: a broad body, a tower and two shoulders.
  static std::vector<Ellipsoid> defaultShape();
  // Throws engine::InputError naming the field when a value is unusable.
  void validate() const;
};

}  // namespace clouds
