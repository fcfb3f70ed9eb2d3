#include "samples/sky_scene/scene_loader.h"

#include "engine/scene/json_object.h"
#include "engine/scene/scene_file.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "vkclouds/cloud_json.h"

namespace sky_scene {

void applySceneFile(const std::filesystem::path& file, SceneSettings& settings) {
  const engine::SceneFile scene = engine::loadSceneFile(file, {"clouds", "cloud_field", "cloud_quality"});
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
  for (const engine::JsonObject& entry : root.objects("clouds")) {
    vkclouds::CloudDesc cloud;
    throwOnError(vkclouds::parseCloudJson(entry.value().dump(), entry.where(), base, cloud));
    settings.densityOf.push_back(static_cast<uint32_t>(settings.clouds.size()));
    settings.clouds.push_back(cloud);
  }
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
  }
  if (root.has("cloud_quality")) {
    const engine::JsonObject quality = root.object("cloud_quality");
    throwOnError(vkclouds::parseQualityJson(quality.value().dump(), quality.where(), settings.quality));
  }
}

}  // namespace sky_scene
