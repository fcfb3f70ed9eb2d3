// The public JSON writers (vkclouds/cloud_json.h): the inverse of the readers, key for key, so that a written
// description reads back to the same value (tests/api/cloud_json_round_trip_test.cpp).
#include <nlohmann/json.hpp>

#include "engine/core/input_error.h"
#include "engine/scene/json_object.h"
#include "modules/clouds/api/api_errors.h"
#include "vkclouds/cloud_json.h"

namespace vkclouds {
namespace {

nlohmann::json arrayOf(Vec3 v) { return engine::jsonArray({v.x, v.y, v.z}); }

const char* ruleName(Rule rule) {
  switch (rule) {
    case Rule::Dobashi: return "dobashi";
    case Rule::DobashiWind: return "dobashi_wind";
    case Rule::Fan2014: return "fan2014";
  }
  throw engine::InputError("rule " + std::to_string(static_cast<int>(rule)) + " is not a Rule");
}

void writeSimulation(const Simulation& s, nlohmann::json& o) {
  o["grid"] = {s.gridX, s.gridY, s.gridZ};
  o["rule"] = ruleName(s.rule);
  o["t_ext"] = s.extinctionDelay;
  o["seed"] = s.seed;
  o["steps_per_second"] = s.stepsPerSecond;
  o["warm_up_steps"] = s.warmUpSteps;
  o["dynamics"] = s.dynamics;
  if (!s.shape.empty()) {
    nlohmann::json& shape = o["shape"] = nlohmann::json::array();
    for (const Ellipsoid& e : s.shape) shape.push_back({{"center", arrayOf(e.center)}, {"radii", arrayOf(e.radii)}});
  }
  o["probabilities"] = {{"p_hum", s.humidity}, {"p_act", s.activation}, {"p_ext", s.extinction},
                        {"ext_top_boost", s.extinctionTopBoost}};
  o["init"] = {{"mode", s.dobashiInitialState ? "dobashi" : "random"}, {"p_hum", s.initialHumidity},
               {"p_act", s.initialActivation}};
  if (s.wind) o["wind"] = {{"bottom", s.windBottom}, {"top", s.windTop}, {"layers", s.windLayers}};
  nlohmann::json& density = o["density"] = {{"precision", s.floatDensity ? "float" : "half"}};
  if (s.densityRadius != 0) density["radius"] = s.densityRadius;  // 0: the context quality's radius
}

void writeOptics(const Optics& optics, nlohmann::json& o) {
  o["extinction"] = optics.extinction;
  o["albedo"] = optics.albedo;
  o["ambient"] = optics.ambient;
  o["phase_g"] = optics.phaseG;
  o["phase_g2"] = optics.phaseG2;
  o["phase_weight2"] = optics.phaseWeight2;
  const bool escape = optics.model != ScatteringModel::Octaves;
  if (!escape) o["forward_solid_angle"] = optics.forwardSolidAngle;  // the escape and orders models refuse it
  const char* model = optics.model == ScatteringModel::Orders ? "orders" : escape ? "escape" : "octaves";
  o["multiple_scattering"] = {{"model", model},
                              {"octaves", optics.octaves},
                              {"attenuation", optics.octaveAttenuation},
                              {"contribution", optics.octaveContribution},
                              {"eccentricity", optics.octaveEccentricity}};
  if (escape) o["multiple_scattering"]["escape"] = optics.escape;
  if (optics.model == ScatteringModel::Orders) o["multiple_scattering"]["orders"] = optics.orders;
}

}  // namespace

Error writeCloudJson(const CloudDesc& cloud, const std::string& densityFile, std::string& json) {
  return clouds::api::guarded("vkclouds::writeCloudJson", [&] {
    if (cloud.isStatic && densityFile.empty())
      throw engine::InputError("a static cloud needs the name of the .npy file its density is saved to");
    nlohmann::json o = nlohmann::json::object();
    if (cloud.isStatic)
      o["density_file"] = densityFile;  // the CA keys would mean nothing beside it (the reader refuses them)
    else
      writeSimulation(cloud.simulation, o);
    const Placement& place = cloud.placement;
    o["position"] = arrayOf(place.center);
    o["size"] = arrayOf(place.size);
    o["velocity"] = arrayOf(place.velocity);
    o["quarter_turns"] = place.quarterTurns;
    o["mirrored"] = place.mirrored;
    writeOptics(cloud.optics, o);
    json = o.dump(2);
  });
}

Error writeQualityJson(const Quality& q, std::string& json) {
  return clouds::api::guarded("vkclouds::writeQualityJson", [&] {
    const nlohmann::json o = {{"samples_per_voxel", q.samplesPerVoxel},
                              {"max_steps", q.maxSteps},
                              {"light_scale", q.lightScale},
                              {"light_update_interval", q.lightUpdateInterval},
                              {"light_update_frames", q.lightUpdateFrames},
                              {"light_sweep", q.lightSweep == LightSweep::PerSlice ? "per_slice" : "rays"},
                              {"scattering_orders", q.scatteringOrders},
                              {"density_radius", q.densityRadius},
                              {"render_scale", q.renderScale},
                              {"full_resolution_pixels", q.fullResolutionPixels},
                              {"jitter", q.jitter},
                              {"transmittance_cutoff", q.transmittanceCutoff},
                              {"max_distance", q.maxDistance},
                              {"update_budget_ms", q.updateBudgetMs},
                              {"catch_up_steps", q.catchUpSteps},
                              {"lod_pixels_per_cell", q.lodPixelsPerCell},
                              {"lod_minimum", q.lodMinimum},
                              {"tiny_cloud_pixels", q.tinyCloudPixels},
                              {"light_cell_depth", q.lightCellDepth},
                              {"shadow_map_size", q.shadowMapSize},
                              {"shadow_distance", q.shadowDistance},
                              {"inter_cloud_shadows", q.interCloudShadows},
                              {"temporal", q.temporal}};
    json = o.dump(2);
  });
}

}  // namespace vkclouds
