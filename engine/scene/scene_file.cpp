#include "engine/scene/scene_file.h"

#include "engine/scene/json_object.h"

namespace engine {

SceneFile parseScene(const nlohmann::json& document, const std::string& name, const std::filesystem::path& baseDirectory,
                     const std::vector<std::string>& moduleKeys) {
  const JsonObject root(document, name);
  std::vector<std::string_view> keys = {"camera", "sun", "sky", "terrain", "terrain_detail"};
  keys.insert(keys.end(), moduleKeys.begin(), moduleKeys.end());
  root.allowKeys(keys);

  SceneFile scene;
  scene.document = document;
  if (root.has("camera")) {
    const JsonObject camera = root.object("camera");
    camera.allowKeys({"position", "yaw", "pitch", "fov"});
    scene.camera.position = camera.vec3("position", scene.camera.position, -1e7f, 1e7f);
    scene.camera.yawDegrees = static_cast<float>(camera.number("yaw", scene.camera.yawDegrees, -360, 360));
    scene.camera.pitchDegrees = static_cast<float>(camera.number("pitch", scene.camera.pitchDegrees, -89, 89));
    scene.camera.fovYDegrees = static_cast<float>(camera.number("fov", scene.camera.fovYDegrees, 1, 170));
  }
  Environment& env = scene.environment;
  if (root.has("sun")) {
    const JsonObject sun = root.object("sun");
    sun.allowKeys({"azimuth", "elevation", "intensity", "color"});
    env.sunAzimuthDegrees = static_cast<float>(sun.number("azimuth", env.sunAzimuthDegrees, -360, 360));
    env.sunElevationDegrees = static_cast<float>(sun.number("elevation", env.sunElevationDegrees, -90, 90));
    env.sunIntensity = static_cast<float>(sun.number("intensity", env.sunIntensity, 0, 1000));
    env.sunColor = sun.vec3("color", env.sunColor, 0, 100);
  }
  if (root.has("sky")) {
    const JsonObject sky = root.object("sky");
    sky.allowKeys({"zenith", "horizon", "fog_density", "fog_height_falloff"});
    env.skyZenith = sky.vec3("zenith", env.skyZenith, 0, 100);
    env.skyHorizon = sky.vec3("horizon", env.skyHorizon, 0, 100);
    env.fogDensity = static_cast<float>(sky.number("fog_density", env.fogDensity, 0, 1));
    env.fogHeightFalloff = static_cast<float>(sky.number("fog_height_falloff", env.fogHeightFalloff, 0, 1));
  }
  if (root.has("terrain")) {
    std::filesystem::path terrain = root.string("terrain", "");
    if (terrain.empty()) root.fail("terrain", "expected a file name");
    scene.terrain = terrain.is_absolute() ? terrain : baseDirectory / terrain;
  }
  if (root.has("terrain_detail")) scene.terrainDetail = static_cast<float>(root.number("terrain_detail", 1.0, 0.01, 100));
  return scene;
}

nlohmann::json sceneJson(const SceneFile& scene, const std::filesystem::path& baseDirectory) {
  const Camera& camera = scene.camera;
  const Environment& env = scene.environment;
  nlohmann::json root = {
      {"camera", {{"position", jsonArray(camera.position)},
                  {"yaw", jsonNumber(camera.yawDegrees)},
                  {"pitch", jsonNumber(camera.pitchDegrees)},
                  {"fov", jsonNumber(camera.fovYDegrees)}}},
      {"sun", {{"azimuth", jsonNumber(env.sunAzimuthDegrees)},
               {"elevation", jsonNumber(env.sunElevationDegrees)},
               {"intensity", jsonNumber(env.sunIntensity)},
               {"color", jsonArray(env.sunColor)}}},
      {"sky", {{"zenith", jsonArray(env.skyZenith)},
               {"horizon", jsonArray(env.skyHorizon)},
               {"fog_density", jsonNumber(env.fogDensity)},
               {"fog_height_falloff", jsonNumber(env.fogHeightFalloff)}}}};
  if (scene.terrain) {
    const std::filesystem::path terrain = std::filesystem::absolute(*scene.terrain).lexically_normal();
    const std::filesystem::path relative = terrain.lexically_relative(std::filesystem::absolute(baseDirectory).lexically_normal());
    const bool below = !relative.empty() && *relative.begin() != "..";
    root["terrain"] = (below ? relative : terrain).generic_string();
  }
  if (scene.terrainDetail) root["terrain_detail"] = jsonNumber(*scene.terrainDetail);
  return root;
}

SceneFile loadSceneFile(const std::filesystem::path& file, const std::vector<std::string>& moduleKeys) {
  return parseScene(readJsonFile(file.string()), file.string(), file.parent_path(), moduleKeys);
}

}  // namespace engine
