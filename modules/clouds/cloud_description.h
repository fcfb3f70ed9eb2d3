#pragma once
// One cloud as a scene file or `cloudsim --cloud` describes it (JSON):
//
//   { "grid": [64, 64, 64], "rule": "fan2014", "t_ext": 2, "seed": 1,
//     "steps_per_second": 10, "warm_up_steps": 0, "dynamics": true,
//     "shape": [{"center": [0.5, 0.42, 0.5], "radii": [0.42, 0.3, 0.4]}],
//     "probabilities": {"p_hum": 0.05, "p_act": 0.001, "p_ext": 0.02, "ext_top_boost": 1},
//     "init": {"mode": "random"},                 // or {"mode": "dobashi", "p_hum": 0.5, "p_act": 0.5}
//     "wind": {"bottom": 0.0, "top": 0.2},        // cells per step, or {"layers": [...]}; absent: no wind
//     "density": {"radius": 1, "precision": "half"},   // or "float": rg32f pairs
//     "position": [300, 1250, -800], "size": [2400, 1600, 2400],   // box centre and size, metres
//     "velocity": [8, 0, 0],                                        // drift, metres per second
//     "extinction": 0.04, "albedo": 0.95, "ambient": 1, "phase_g": 0.3,
//     "phase_g2": 0.8, "phase_weight2": 0, "forward_solid_angle": 0.4,
//     "multiple_scattering": {"octaves": 3, "attenuation": 0.5, "contribution": 0.5, "eccentricity": 0.5},
//     "density_file": "cloud.npy" }   // a static density instead of the CA
//
// Every key is optional; defaults are documented in docs/clouds_simulation.md
// and docs/clouds_rendering.md. File paths are relative to the describing file.
// (io/cloud_json.h reads it; the public API's vkclouds::CloudDesc converts to it.)
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "modules/clouds/light/scattering.h"
#include "modules/clouds/sim/cloud_simulation.h"

namespace clouds {

struct CloudPlacement {
  glm::dvec3 center{300.0, 1250.0, -800.0};  // metres, world, at time 0
  glm::dvec3 size{2400.0, 1600.0, 2400.0};
  glm::dvec3 velocity{0.0};                   // metres per second: the whole cloud drifts
  uint32_t orientation = 0;  // the density turned or mirrored in the box (render/cloud_orientation.h)
  glm::dvec3 boxMin(double seconds = 0.0) const { return center + velocity * seconds - 0.5 * size; }
};

// A density that does not evolve, values in [0, 1], x fastest.
struct StaticVolume {
  GridSize grid;
  std::vector<float> values;
};

struct CloudDescription {
  SimulationSettings simulation;
  // CA steps a scene runs when it creates the cloud (at load time), so it
  // opens on a formed cloud. Tools that run exact step counts ignore it.
  uint32_t warmUpSteps = 0;
  bool densityRadiusGiven = false;  // else the quality setting's radius applies
  CloudPlacement placement;
  Scattering scattering;
  std::shared_ptr<const StaticVolume> staticDensity;  // instead of the CA when set
};

}  // namespace clouds
