#pragma once
// What a path tracer needs to render the clouds sky_scene just drew (tools/reference/, docs/reference.md): each
// cloud's density as the last frame marched it (cloud_N.npy, float32 (Z, Y, X)) and the box it filled, its
// optics, the camera, the sun and the image size (reference.json), in vkclouds' conventions.
#include <filesystem>

#include "engine/scene/camera.h"
#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

// InputError unless every cloud of `scene` can be dumped: one shown turned or mirrored cannot (the reference takes
// densities as they are placed). sky_scene checks it before drawing.
void checkReferenceDumpable(const SceneSettings& scene);

// Writes into `folder` (made if missing). InputError for a cloud shown turned or mirrored (the reference takes
// densities as they are placed) and for a failed write.
void writeReferenceDump(const std::filesystem::path& folder, SkyRenderer& renderer, const engine::Camera& camera,
                        VkExtent2D extent);

}  // namespace sky_scene
