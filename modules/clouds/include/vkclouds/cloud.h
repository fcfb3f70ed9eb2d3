#pragma once
// vkclouds: what one cloud is, as plain data. A cloud is a cellular-automaton
// simulation (Fan et al. 2014) or a static density, placed in the world and
// lit with its own optics. Every field has a working default; ranges are
// checked by Context::addCloud, which names the field it rejects.
#include <cstdint>
#include <vector>

#include "vkclouds/export.h"

namespace vkclouds {

struct Vec3 {
  float x = 0.0f, y = 0.0f, z = 0.0f;
};

enum class Rule {
  Dobashi,      // Dobashi et al. 2000, eq. 4
  DobashiWind,  // eq. 5
  Fan2014,      // the paper's rule with upward convection (eq. 6)
};

// An ellipsoid of the cloud's shape, in fractions of the grid (0..1 per axis):
// the CA's probabilities fall off from its centre and are 0 outside every ellipsoid.
struct Ellipsoid {
  Vec3 center{0.5f, 0.5f, 0.5f};
  Vec3 radii{0.4f, 0.4f, 0.4f};
};

struct Simulation {
  uint32_t gridX = 64, gridY = 64, gridZ = 64;  // cells; x fastest in memory
  Rule rule = Rule::Fan2014;
  uint32_t extinctionDelay = 2;  // T_ext in steps
  uint32_t seed = 1;
  std::vector<Ellipsoid> shape;  // empty: the default cumulus (a body, a tower, two shoulders)
  double humidity = 0.1, activation = 0.001, extinction = 0.01;  // probabilities at an ellipsoid's centre
  double extinctionTopBoost = 1.0;  // how much faster clouds dissolve at their tops
  // Initial state: random 0/1 (the paper), or Dobashi's thresholds on hum and act.
  bool dobashiInitialState = false;
  double initialHumidity = 0.5, initialActivation = 0.5;
  // Height-dependent advection along +z, cells per step, bottom to top (or one value per layer).
  bool wind = false;
  double windBottom = 0.0, windTop = 0.2;
  std::vector<double> windLayers;
  uint32_t densityRadius = 0;  // smoothing kernel radius in cells; 0: the context quality's radius
  bool floatDensity = false;   // rg32f density pairs instead of rg16f
  double stepsPerSecond = 10.0;
  bool dynamics = true;        // false: frozen, no CA pass at all
  uint32_t warmUpSteps = 0;    // steps run when the cloud is added, so it opens formed
};

// A density that does not evolve: gridX * gridY * gridZ values in [0, 1], x fastest.
struct StaticDensity {
  uint32_t gridX = 0, gridY = 0, gridZ = 0;
  std::vector<float> values;
};

struct Placement {
  Vec3 center{300.0f, 1250.0f, -800.0f};  // metres, world: the box's centre when the placement is set
  Vec3 size{2400.0f, 1600.0f, 2400.0f};   // metres
  Vec3 velocity{0.0f, 0.0f, 0.0f};        // metres per second: the cloud drifts from `center`
  // The density turned in the box about the vertical, in quarter turns clockwise seen from above (0-3; the
  // density's +x turns to the world's +z), and mirrored (its x flipped) first: instances that share a
  // simulation look different. The box stays axis-aligned: with an odd turn `size` is along the turned axes.
  uint32_t quarterTurns = 0;
  bool mirrored = false;
};

// How light that scatters more than once is approximated (docs/clouds_rendering.md, "Multiple scattering"):
// Orders (the default) and Escape, fitted to a path tracer, or the paper's forward-scattering light volume with
// octaves (Octaves; with octaves = 1 the paper's model itself). Orders is Escape with the light that travels around
// the cloud added (the scattering orders, swept on the light volume's grid), its constants fitted with them.
enum class ScatteringModel { Escape, Octaves, Orders };

struct Optics {
  double extinction = 0.04;        // per metre at density 1
  double albedo = 0.95;            // single-scattering albedo, in [0, 1]
  double ambient = 1.0;            // scale of the view's ambient (sky) radiance
  double forwardSolidAngle = 0.4;  // Harris's forward cone, steradians (the Octaves model only)
  double phaseG = 0.3, phaseG2 = 0.8, phaseWeight2 = 0.0;  // Henyey-Greenstein lobes, |g| < 1
  ScatteringModel model = ScatteringModel::Orders;
  // Multiple-scattering octaves, including single scattering (1: single scattering only): octave i sees the
  // light volume with extinction a^i, weight b^i (Escape and Orders: (albedo b)^i, b up to 4), asymmetry c^i.
  int octaves = 3;
  double octaveAttenuation = 0.42, octaveContribution = 0.64, octaveEccentricity = 0.48;
  // Escape and Orders: how fast multiply scattered light escapes near the cloud's surface (0: never).
  double escape = 0.41;
  double orders = 0.75;  // Orders: the weight of the scattering orders (0 to 10)

  // The Octaves model with the parameters it was tuned with (a = b = c = 1/2, ambient 0.6).
  VKCLOUDS_API static Optics octavesModel();
  // The Escape model with the constants fitted for it alone (a = 0.55, b = 2.4, c = 0, beta = 0.15).
  VKCLOUDS_API static Optics escapeModel();
};

struct CloudDesc {
  Simulation simulation;
  bool isStatic = false;  // true: `staticDensity` instead of the simulation
  StaticDensity staticDensity;
  Placement placement;
  Optics optics;
};

}  // namespace vkclouds
