#pragma once
// What sky_scene prints, headless or in a window: the device, the clouds and
// quality at start, the GPU time of every pass and the clouds' work at exit,
// and the files it writes.
#include <filesystem>
#include <vector>

#include "engine/gpu/context.h"
#include "engine/platform/frame_recorder.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

engine::GpuContextOptions contextOptions(const Options& options);
void printDevice(const engine::GpuContext& context);
void printClouds(const SceneSettings& scene);
// Linear HDR RGBA pixels as a float32 (height, width, 4) .npy.
void writeRaw(const std::filesystem::path& file, VkExtent2D extent, const std::vector<float>& pixels);
// The pass timings, the clouds' work and the validation count; returns the exit code (engine::reportValidation).
int printSummary(engine::GpuContext& context, const engine::FrameRecorder& recorder, const SkyRenderer& renderer);

}  // namespace sky_scene
