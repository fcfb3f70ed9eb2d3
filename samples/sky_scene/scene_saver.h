#pragma once
// Saving a sky_scene as a scene file that --scene loads back to the same
// settings (what the panel's "save scene" writes): the camera, sun and sky,
// terrain, exposure, the clouds as a list (a generated field too, so edits
// of single clouds are kept; instances as "instance_of") and the quality.
#include <filesystem>

#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

// Writes `scene` to `file` (replacing it; written whole or not at all). A
// static cloud's density goes to `<file stem>.cloud<N>.npy` beside it.
// Throws engine::InputError naming the file when it cannot be written.
void saveSceneFile(const std::filesystem::path& file, const SceneSettings& scene);

}  // namespace sky_scene
