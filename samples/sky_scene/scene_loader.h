#pragma once
// A sky_scene scene file (README, "Scene file") applied over a scene's
// settings: camera, sun and sky, terrain, the listed clouds and a generated
// cloud field, the cloud quality. Throws engine::InputError naming the key.
#include <filesystem>

#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

void applySceneFile(const std::filesystem::path& file, SceneSettings& scene);

}  // namespace sky_scene
