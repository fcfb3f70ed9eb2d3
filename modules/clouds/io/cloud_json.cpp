#include "modules/clouds/io/cloud_json.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "engine/core/input_error.h"
#include "modules/clouds/io/ca_io.h"
#include "vkclouds/cloud_json.h"
#include "shared/cloud_render_interface.h"

namespace clouds {
namespace {

GridSize parseGrid(const engine::JsonObject& object) {
  GridSize size;
  if (!object.has("grid")) return size;
  const glm::vec3 grid = object.vec3("grid", glm::vec3(64.0f), 1.0f, 4096.0f);
  for (int a = 0; a < 3; ++a)
    if (grid[a] != std::floor(grid[a])) object.fail("grid", "sizes must be whole numbers of cells");
  return {static_cast<uint32_t>(grid.x), static_cast<uint32_t>(grid.y), static_cast<uint32_t>(grid.z)};
}

// A description's keys: the simulation's (public, vkclouds::kSimulationKeys), then where it is and how it scatters.
constexpr std::array<std::string_view, 14> kPlacementAndOpticsKeys = {
    "position", "size", "extinction", "albedo", "ambient", "phase_g", "phase_g2", "phase_weight2",
    "forward_solid_angle", "multiple_scattering", "density_file", "velocity", "quarter_turns", "mirrored"};
constexpr auto kCloudKeys = [] {
  std::array<std::string_view, vkclouds::kSimulationKeys.size() + kPlacementAndOpticsKeys.size()> all{};
  std::copy(vkclouds::kSimulationKeys.begin(), vkclouds::kSimulationKeys.end(), all.begin());
  std::copy(kPlacementAndOpticsKeys.begin(), kPlacementAndOpticsKeys.end(), all.begin() + vkclouds::kSimulationKeys.size());
  return all;
}();

}  // namespace

CloudDescription parseCloud(const engine::JsonObject& object, const std::filesystem::path& baseDirectory) {
  object.allowKeys(kCloudKeys);
  CloudDescription cloud;
  SimulationSettings& s = cloud.simulation;
  CaConfig& ca = s.ca;
  ca.size = parseGrid(object);
  ca.rule = parseRule(object.choice("rule", ruleName(ca.rule), {"dobashi", "dobashi_wind", "fan2014"}));
  ca.extinctionDelay = static_cast<uint32_t>(object.integer("t_ext", static_cast<int>(ca.extinctionDelay), 0, 255));
  ca.seed = object.unsignedInteger("seed", ca.seed);
  s.stepsPerSecond = object.number("steps_per_second", s.stepsPerSecond, 0.001, 10000);
  cloud.warmUpSteps = static_cast<uint32_t>(object.integer("warm_up_steps", static_cast<int>(cloud.warmUpSteps), 0, 100000));
  s.dynamics = object.boolean("dynamics", s.dynamics);

  if (object.has("shape")) {
    ca.shape.clear();
    for (const engine::JsonObject& e : object.objects("shape")) {
      e.allowKeys({"center", "radii"});
      ca.shape.push_back({e.vec3("center", glm::vec3(0.5f), -10.0f, 10.0f), e.vec3("radii", glm::vec3(0.4f), 1e-3f, 10.0f)});
    }
    if (ca.shape.empty()) object.fail("shape", "needs at least one ellipsoid");
    if (ca.shape.size() > kMaxShapeEllipsoids)
      object.fail("shape", "has " + std::to_string(ca.shape.size()) + " ellipsoids, at most " + std::to_string(kMaxShapeEllipsoids));
  }
  if (object.has("probabilities")) {
    const engine::JsonObject p = object.object("probabilities");
    p.allowKeys({"p_hum", "p_act", "p_ext", "ext_top_boost"});
    ca.probabilities.humidity = p.number("p_hum", ca.probabilities.humidity, 0, 1);
    ca.probabilities.activation = p.number("p_act", ca.probabilities.activation, 0, 1);
    ca.probabilities.extinction = p.number("p_ext", ca.probabilities.extinction, 0, 1);
    ca.probabilities.extinctionTopBoost = p.number("ext_top_boost", ca.probabilities.extinctionTopBoost, 0, 100);
  }
  if (object.has("init")) {
    const engine::JsonObject init = object.object("init");
    init.allowKeys({"mode", "p_hum", "p_act"});
    ca.initial.dobashiThresholds = init.choice("mode", "random", {"random", "dobashi"}) == "dobashi";
    ca.initial.humidity = init.number("p_hum", ca.initial.humidity, 0, 1);
    ca.initial.activation = init.number("p_act", ca.initial.activation, 0, 1);
  }
  if (object.has("wind")) {
    const engine::JsonObject wind = object.object("wind");
    wind.allowKeys({"bottom", "top", "layers"});
    ca.wind.enabled = true;
    ca.wind.bottom = wind.number("bottom", 0.0, 0, 1);
    ca.wind.top = wind.number("top", ca.wind.top, 0, 1);
    ca.wind.layers = wind.numbers("layers", 0, 1);
  }
  if (object.has("density")) {
    const engine::JsonObject density = object.object("density");
    density.allowKeys({"radius", "precision"});
    cloud.densityRadiusGiven = density.has("radius");
    s.densityRadius = static_cast<uint32_t>(density.integer("radius", static_cast<int>(s.densityRadius), 0,
                                                            static_cast<int>(DensityKernel::kMaxRadius)));
    s.densityPrecision = density.choice("precision", "half", {"half", "float"}) == "float" ? DensityPrecision::Float
                                                                                           : DensityPrecision::Half;
  }
  CloudPlacement& place = cloud.placement;
  place.center = glm::dvec3(object.vec3("position", glm::vec3(place.center), -1e7f, 1e7f));
  place.size = glm::dvec3(object.vec3("size", glm::vec3(place.size), 1e-3f, 1e6f));
  place.velocity = glm::dvec3(object.vec3("velocity", glm::vec3(place.velocity), -1e4f, 1e4f));
  place.orientation = static_cast<uint32_t>(object.integer("quarter_turns", 0, 0, 3)) + (object.boolean("mirrored", false) ? 4u : 0u);
  Scattering& optics = cloud.scattering;
  // The model first: the keys it does not take are refused, those not given take its defaults (the octaves
  // model's a = b = c = 1/2, ambient 0.6; the escape model's constants fitted without the orders).
  const std::optional<engine::JsonObject> ms =
      object.has("multiple_scattering") ? std::optional(object.object("multiple_scattering")) : std::nullopt;
  if (ms) ms->allowKeys({"model", "octaves", "attenuation", "contribution", "eccentricity", "escape", "orders"});
  const std::string model = ms ? ms->choice("model", "orders", {"orders", "escape", "octaves"}) : "orders";
  const bool escape = model != "octaves";
  if (!escape) {
    const Scattering octaves = Scattering::octavesModel();
    optics.multiple = octaves.multiple;
    optics.ambient = octaves.ambient;
    if (ms->has("escape")) ms->fail("escape", "has no effect in the octaves model");
  } else if (object.has("forward_solid_angle")) {
    object.fail("forward_solid_angle", "has no effect in the " + model + " model (its light volume is the plain transmittance)");
  }
  if (model == "escape") optics.multiple = MultipleScattering::escapeModel();
  if (ms && model != "orders" && ms->has("orders")) ms->fail("orders", "has no effect in the " + model + " model");
  optics.extinction = object.number("extinction", optics.extinction, 0, 1e6);
  optics.albedo = object.number("albedo", optics.albedo, 0, 1);
  optics.ambient = object.number("ambient", optics.ambient, 0, 100);
  optics.phase.g1 = object.number("phase_g", optics.phase.g1, -1, 1);
  optics.phase.g2 = object.number("phase_g2", optics.phase.g2, -1, 1);
  optics.phase.weight2 = object.number("phase_weight2", optics.phase.weight2, 0, 1);
  optics.forwardSolidAngle = object.number("forward_solid_angle", optics.forwardSolidAngle, 0, 4 * M_PI);
  if (ms) {
    MultipleScattering& m = optics.multiple;
    m.octaves = ms->integer("octaves", m.octaves, 1, static_cast<int>(shared::kMaxScatteringOctaves));
    m.attenuation = ms->number("attenuation", m.attenuation, 0, 1);
    m.contribution = ms->number("contribution", m.contribution, 0, escape ? 4 : 1);
    m.eccentricity = ms->number("eccentricity", m.eccentricity, 0, 1);
    m.escape = ms->number("escape", m.escape, 0, 100);
    m.orders = ms->number("orders", m.orders, 0, 10);
  }
  optics.validate(object.where());
  if (object.has("density_file")) {
    // A static density has no automaton: a CA key beside it would be silently ignored.
    for (const std::string_view key : vkclouds::kSimulationKeys)
      if (object.has(key)) object.fail(key, "has no effect with density_file (a static density is not simulated)");
    std::filesystem::path file = object.string("density_file", "");
    if (file.empty()) object.fail("density_file", "expected a file name");
    auto volume = std::make_shared<StaticVolume>();
    volume->values = loadDensity(file.is_absolute() ? file : baseDirectory / file, volume->grid);
    cloud.staticDensity = volume;
  }
  try {
    ca.validate();
  } catch (const engine::InputError& error) {
    throw engine::InputError(object.where() + ": " + error.what());
  }
  return cloud;
}

CloudDescription loadCloudFile(const std::string& file) {
  const nlohmann::json document = engine::readJsonFile(file);
  return parseCloud(engine::JsonObject(document, file), std::filesystem::path(file).parent_path());
}

void applyQuality(CloudQuality& quality, const engine::JsonObject& o) {
  o.allowKeys({"preset", "samples_per_voxel", "max_steps", "light_scale", "light_update_interval", "density_radius",
               "render_scale", "jitter", "transmittance_cutoff", "max_distance", "update_budget_ms", "catch_up_steps",
               "lod_pixels_per_cell", "lod_minimum", "shadow_map_size", "shadow_distance", "inter_cloud_shadows",
               "temporal", "light_update_frames", "light_sweep", "scattering_orders", "tiny_cloud_pixels",
               "light_cell_depth", "full_resolution_pixels"});
  if (o.has("preset")) quality = CloudQuality::preset(o.choice("preset", "medium", {"low", "medium", "high", "ultra"}));
  quality.samplesPerVoxel = o.number("samples_per_voxel", quality.samplesPerVoxel, 0.01, 64);
  quality.maxSteps = static_cast<unsigned>(o.integer("max_steps", static_cast<int>(quality.maxSteps), 1, 4096));
  quality.lightScale = o.number("light_scale", quality.lightScale, 0.25, 1);
  quality.lightUpdateInterval = o.number("light_update_interval", quality.lightUpdateInterval, 0, 3600);
  quality.densityRadius = static_cast<unsigned>(o.integer("density_radius", static_cast<int>(quality.densityRadius), 0, 4));
  quality.renderScale = o.number("render_scale", quality.renderScale, 0.5, 1);
  quality.fullResolutionPixels = o.number("full_resolution_pixels", quality.fullResolutionPixels, 0, 1e8);
  quality.jitter = o.boolean("jitter", quality.jitter);
  quality.transmittanceCutoff = o.number("transmittance_cutoff", quality.transmittanceCutoff, 0, 1);
  quality.maxDistance = o.number("max_distance", quality.maxDistance, 1, 1e7);
  quality.updateBudgetMs = o.number("update_budget_ms", quality.updateBudgetMs, 0, 1000);
  quality.catchUpSteps = static_cast<unsigned>(o.integer("catch_up_steps", static_cast<int>(quality.catchUpSteps), 1, 10000));
  quality.lodPixelsPerCell = o.number("lod_pixels_per_cell", quality.lodPixelsPerCell, 0, 64);
  quality.lodMinimum = o.number("lod_minimum", quality.lodMinimum, 0.01, 1);
  quality.tinyCloudPixels = o.number("tiny_cloud_pixels", quality.tinyCloudPixels, 0, 256);
  quality.lightCellDepth = o.number("light_cell_depth", quality.lightCellDepth, 0, 100);
  quality.shadowMapSize = static_cast<unsigned>(o.integer("shadow_map_size", static_cast<int>(quality.shadowMapSize), 16, 8192));
  quality.shadowDistance = o.number("shadow_distance", quality.shadowDistance, 100, 1e6);
  quality.interCloudShadows = o.boolean("inter_cloud_shadows", quality.interCloudShadows);
  quality.temporal = static_cast<unsigned>(o.integer("temporal", static_cast<int>(quality.temporal), 1, 16));
  if (quality.temporal != 1 && quality.temporal != 4 && quality.temporal != 16) o.fail("temporal", "must be 1 (off), 4 or 16");
  quality.lightUpdateFrames =
      static_cast<unsigned>(o.integer("light_update_frames", static_cast<int>(quality.lightUpdateFrames), 0, 16));
  const bool perSlice = quality.lightSweep == LightSweepMethod::PerSlice;
  quality.lightSweep = o.choice("light_sweep", perSlice ? "per_slice" : "rays", {"rays", "per_slice"}) == "per_slice"
                           ? LightSweepMethod::PerSlice
                           : LightSweepMethod::Rays;
  quality.scatteringOrders =
      static_cast<unsigned>(o.integer("scattering_orders", static_cast<int>(quality.scatteringOrders), 1, 16));
  quality.validate();
}

}  // namespace clouds
