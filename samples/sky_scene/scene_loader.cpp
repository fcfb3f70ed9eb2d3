#include "samples/sky_scene/scene_loader.h"

#include <algorithm>
#include <optional>

#include "engine/scene/json_object.h"
#include "engine/scene/scene_file.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "vkclouds/cloud_field.h"
#include "vkclouds/cloud_json.h"

namespace sky_scene {

namespace {

// clouds[index]: a description of its own, or an instance of an earlier cloud's density.
void addListedCloud(const engine::JsonObject& entry, const std::string& base, uint32_t index, SceneSettings& settings) {
  nlohmann::json body = entry.value();
  std::optional<uint32_t> source;
  if (entry.has("instance_of")) {
    if (index == 0) entry.fail("instance_of", "the first cloud has no earlier cloud to show");
    source = static_cast<uint32_t>(entry.integer("instance_of", 0, 0, static_cast<int>(index) - 1));
    for (const auto& [key, value] : entry.value().items())
      if (isDensityKey(key)) entry.fail(key, "does not apply to an instance (it shows clouds[" + std::to_string(*source) + "]'s density)");
    body.erase("instance_of");
  }
  vkclouds::CloudDesc cloud;
  throwOnError(vkclouds::parseCloudJson(body.dump(), entry.where(), base, cloud));
  uint32_t densityOf = index;
  if (source) {
    const vkclouds::CloudDesc& shown = settings.clouds[*source];
    cloud.simulation = shown.simulation;
    cloud.isStatic = shown.isStatic;
    cloud.staticDensity = shown.staticDensity;
    densityOf = settings.densityOf[*source];  // an instance of an instance shows the same density
  }
  settings.densityOf.push_back(densityOf);
  settings.clouds.push_back(std::move(cloud));
}

}  // namespace

bool isDensityKey(std::string_view key) {
  return key == "density_file" ||
         std::find(vkclouds::kSimulationKeys.begin(), vkclouds::kSimulationKeys.end(), key) != vkclouds::kSimulationKeys.end();
}

void applySceneFile(const std::filesystem::path& file, SceneSettings& settings) {
  const engine::SceneFile scene =
      engine::loadSceneFile(file, {"clouds", "cloud_field", "cloud_quality", "tonemap", "cloud_shadows"});
  settings.camera = scene.camera;
  settings.environment = scene.environment;
  if (scene.terrain) settings.terrain = *scene.terrain;
  if (scene.terrainDetail) settings.terrainDetail = *scene.terrainDetail;
  const engine::JsonObject root(scene.document, file.string());
  const std::string base = file.parent_path().string();
  if (root.has("clouds") || root.has("cloud_field")) {
    settings.clouds.clear();
    settings.densityOf.clear();
  }
  // As many as a field may generate: beyond that a listing is refused before seconds of parsing and gigabytes.
  constexpr std::size_t kMaxClouds = vkclouds::kMaxFieldClouds;
  if (root.has("clouds") && root.value()["clouds"].size() > kMaxClouds)
    root.fail("clouds", "lists " + std::to_string(root.value()["clouds"].size()) + " clouds; at most " + std::to_string(kMaxClouds));
  for (const engine::JsonObject& entry : root.objects("clouds"))
    addListedCloud(entry, base, static_cast<uint32_t>(settings.clouds.size()), settings);
  if (root.has("cloud_field")) {  // generated clouds after the listed ones
    const engine::JsonObject entry = root.object("cloud_field");
    vkclouds::CloudField field;
    throwOnError(vkclouds::parseFieldJson(entry.value().dump(), entry.where(), base, field));
    std::vector<vkclouds::CloudDesc> generated;
    std::vector<uint32_t> densityOf;
    throwOnError(vkclouds::generateField(field, generated, &densityOf));
    const auto first = static_cast<uint32_t>(settings.clouds.size());
    for (uint32_t source : densityOf) settings.densityOf.push_back(first + source);
    settings.clouds.insert(settings.clouds.end(), generated.begin(), generated.end());
    if (settings.clouds.size() > kMaxClouds)
      root.fail("cloud_field", "makes " + std::to_string(settings.clouds.size()) + " clouds with those listed; at most " +
                                   std::to_string(kMaxClouds));
  }
  if (root.has("tonemap")) {
    const engine::JsonObject tonemap = root.object("tonemap");
    tonemap.allowKeys({"exposure"});
    settings.tonemap.exposure = static_cast<float>(tonemap.number("exposure", settings.tonemap.exposure, 0.001, 1000));
  }
  settings.cloudShadows = root.boolean("cloud_shadows", settings.cloudShadows);
  if (root.has("cloud_quality")) {
    const engine::JsonObject quality = root.object("cloud_quality");
    throwOnError(vkclouds::parseQualityJson(quality.value().dump(), quality.where(), settings.quality));
  }
}

}  // namespace sky_scene
