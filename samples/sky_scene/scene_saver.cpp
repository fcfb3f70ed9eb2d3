#include "samples/sky_scene/scene_saver.h"

#include <nlohmann/json.hpp>

#include "engine/platform/file_output.h"
#include "engine/scene/npy.h"
#include "engine/scene/scene_file.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "samples/sky_scene/scene_loader.h"
#include "vkclouds/cloud_json.h"

namespace sky_scene {
namespace {

// clouds[index] as scene files list it; a static density is saved beside `file`.
nlohmann::json cloudJson(const SceneSettings& scene, uint32_t index, const std::filesystem::path& file) {
  const vkclouds::CloudDesc& cloud = scene.clouds[index];
  const uint32_t shows = index < scene.densityOf.size() ? scene.densityOf[index] : index;
  std::string densityFile;
  if (cloud.isStatic && shows == index) {
    densityFile = file.stem().string() + ".cloud" + std::to_string(index) + ".npy";
    const vkclouds::StaticDensity& d = cloud.staticDensity;
    engine::writeNpyFloats(file.parent_path() / densityFile, {d.gridZ, d.gridY, d.gridX}, d.values);
  }
  std::string text;
  vkclouds::CloudDesc written = cloud;
  if (shows != index) written.isStatic = false;  // an instance: its density keys are dropped below
  throwOnError(vkclouds::writeCloudJson(written, densityFile, text));
  nlohmann::json entry = nlohmann::json::parse(text);
  if (shows != index) {
    for (auto key = entry.begin(); key != entry.end();)
      key = isDensityKey(key.key()) ? entry.erase(key) : std::next(key);
    entry["instance_of"] = shows;
  }
  return entry;
}

}  // namespace

void saveSceneFile(const std::filesystem::path& file, const SceneSettings& scene) {
  engine::checkOutputPath(file, "the saved scene");
  engine::SceneFile engineScene;
  engineScene.camera = scene.camera;
  engineScene.environment = scene.environment;
  if (!scene.terrain.empty()) engineScene.terrain = scene.terrain;
  engineScene.terrainDetail = scene.terrainDetail;
  nlohmann::json root = engine::sceneJson(engineScene, file.parent_path());
  root["tonemap"] = {{"exposure", scene.tonemap.exposure}};
  root["cloud_shadows"] = scene.cloudShadows;
  nlohmann::json& clouds = root["clouds"] = nlohmann::json::array();
  for (uint32_t i = 0; i < scene.clouds.size(); ++i) clouds.push_back(cloudJson(scene, i, file));
  std::string quality;
  throwOnError(vkclouds::writeQualityJson(scene.quality, quality));
  root["cloud_quality"] = nlohmann::json::parse(quality);
  engine::writeFileAtomically(file, root.dump(2) + "\n");
}

}  // namespace sky_scene
