#include "samples/sky_scene/reference_dump.h"

#include <nlohmann/json.hpp>

#include <numbers>
#include <string>
#include <system_error>
#include <vector>

#include "engine/core/input_error.h"
#include "engine/platform/file_output.h"
#include "engine/scene/json_object.h"
#include "engine/scene/npy.h"
#include "samples/sky_scene/clouds_adapter.h"

namespace sky_scene {
namespace {

nlohmann::json array(const vkclouds::Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

void checkReferenceDumpable(const SceneSettings& scene) {
  for (std::size_t i = 0; i < scene.clouds.size(); ++i)
    if (scene.clouds[i].placement.quarterTurns != 0 || scene.clouds[i].placement.mirrored)
      throw engine::InputError("--dump-clouds: clouds[" + std::to_string(i) + "] is shown turned or mirrored; the "
                               "reference takes densities as they are placed");
}

void writeReferenceDump(const std::filesystem::path& folder, SkyRenderer& renderer, const engine::Camera& camera,
                        VkExtent2D extent) {
  if (std::error_code error; !std::filesystem::create_directories(folder, error) && error)
    throw engine::InputError("--dump-clouds '" + folder.string() + "': cannot make the folder (" + error.message() + ")");
  const SceneSettings& scene = renderer.settings();
  const engine::Environment& environment = scene.environment;
  // The march lights with irradiance E = pi times the sun's radiance (cloud_march.frag.glsl).
  const glm::vec3 irradiance = environment.sunRadiance() * std::numbers::pi_v<float>;
  nlohmann::json reference = {
      {"width", extent.width},
      {"height", extent.height},
      {"camera", {{"position", engine::jsonArray(camera.position)}, {"forward", engine::jsonArray(camera.forward())},
                  {"fov_y", camera.fovYDegrees}}},
      {"sun", {{"to_sun", engine::jsonArray(environment.sunDirection())}, {"irradiance", engine::jsonArray(irradiance)}}},
      // The uniform sky radiance each cloud's ambient term scales (vkclouds::View::ambientRadiance).
      {"sky", {{"radiance", array(viewOf(camera, environment, extent, 0).ambientRadiance)}}},
      {"exposure", scene.tonemap.exposure},
      {"clouds", nlohmann::json::array()}};
  checkReferenceDumpable(scene);
  for (std::size_t i = 0; i < renderer.cloudIds().size(); ++i) {
    const vkclouds::CloudDesc& cloud = scene.clouds[i];
    std::vector<float> density;
    uint32_t size[3];
    vkclouds::Vec3 boxMin, boxSize;
    throwOnError(renderer.clouds().readDensity(renderer.cloudIds()[i], density, size, boxMin, boxSize),
                 "clouds[" + std::to_string(i) + "]");
    const std::string file = "cloud_" + std::to_string(i) + ".npy";
    engine::writeNpyFloats(folder / file, {size[2], size[1], size[0]}, density);
    reference["clouds"].push_back({{"density", file},
                                   {"box_min", array(boxMin)},
                                   {"box_size", array(boxSize)},
                                   {"extinction", cloud.optics.extinction},
                                   {"albedo", cloud.optics.albedo},
                                   {"phase_g", cloud.optics.phaseG},
                                   {"phase_g2", cloud.optics.phaseG2},
                                   {"phase_weight2", cloud.optics.phaseWeight2}});
  }
  engine::writeFileAtomically(folder / "reference.json", reference.dump(2) + "\n");
}

}  // namespace sky_scene
