#pragma once
// A sky_scene scene file (README, "Scene file") applied over a scene's
// settings: camera, sun and sky, terrain, the listed clouds and a generated
// cloud field, the cloud quality, the exposure and whether clouds shadow the
// ground. Throws engine::InputError naming the key.
//
// A listed cloud with "instance_of": N shows cloud N's simulation (or static
// density) at its own place with its own optics (vkclouds::Context::addInstance);
// it takes no simulation keys.
#include <filesystem>
#include <string_view>

#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

void applySceneFile(const std::filesystem::path& file, SceneSettings& scene);

// Whether a cloud description's key describes its density (its simulation, or a static density file), not
// where it is or how it scatters: an instance takes none.
bool isDensityKey(std::string_view key);

}  // namespace sky_scene
