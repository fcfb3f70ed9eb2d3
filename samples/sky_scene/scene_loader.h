#pragma once
// A sky_scene scene file (README, "Scene file") applied over a scene's
// settings: camera, sun and sky, terrain, the listed clouds and a generated
// cloud field, the cloud quality, the exposure and whether clouds shadow the
// ground. Throws engine::InputError naming the key.
//
// A listed cloud with "instance_of": N shows cloud N's simulation (or static
// density) at its own place with its own optics (vkclouds::Context::addInstance);
// it takes no simulation keys.
#include <array>
#include <filesystem>
#include <string_view>

#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

void applySceneFile(const std::filesystem::path& file, SceneSettings& scene);

// The keys of a cloud description that describe its density, not where it is or how it scatters.
inline constexpr std::array<std::string_view, 13> kDensityKeys = {
    "grid", "rule", "t_ext", "seed", "steps_per_second", "warm_up_steps", "dynamics", "shape", "probabilities", "init",
    "wind", "density", "density_file"};

}  // namespace sky_scene
