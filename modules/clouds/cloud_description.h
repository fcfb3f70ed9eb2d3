#pragma once
// One cloud as a scene file or `cloudsim --cloud` describes it (JSON):
//
//   { "grid": [64, 64, 64], "rule": "fan2014", "t_ext": 2, "seed": 1,
//     "steps_per_second": 10, "dynamics": true,
//     "shape": [{"center": [0.5, 0.42, 0.5], "radii": [0.42, 0.3, 0.4]}],
//     "probabilities": {"p_hum": 0.05, "p_act": 0.001, "p_ext": 0.02, "ext_top_boost": 1},
//     "init": {"mode": "random"},                 // or {"mode": "dobashi", "p_hum": 0.5, "p_act": 0.5}
//     "wind": {"bottom": 0.0, "top": 0.2},        // cells per step, or {"layers": [...]}; absent: no wind
//     "density": {"radius": 1, "precision": "half"} }  // or "float": rg32f pairs
//
// Every key is optional; defaults are documented in docs/clouds_simulation.md.
#include <nlohmann/json.hpp>

#include "engine/scene/json_object.h"
#include "modules/clouds/sim/cloud_simulation.h"

namespace clouds {

struct CloudDescription {
  SimulationSettings simulation;
};

// Throws engine::InputError naming `where` and the key for bad values.
CloudDescription parseCloud(const engine::JsonObject& object);
CloudDescription loadCloudFile(const std::string& file);

}  // namespace clouds
