#pragma once
// The sky scene's frame: the terrain-and-sky pass, the clouds and the
// tonemap assembled into a render graph each frame, drawn into any RenderTarget.
#include <filesystem>
#include <functional>
#include <memory>

#include "engine/graph/transient_pool.h"
#include "engine/passes/frame_uniforms.h"
#include "engine/passes/sky_background.h"
#include "engine/passes/terrain_pass.h"
#include "engine/passes/tonemap_pass.h"
#include "engine/platform/frame_recorder.h"
#include "engine/platform/png.h"
#include "engine/platform/render_target.h"
#include "engine/scene/gpu_mesh.h"
#include "vkclouds/vkclouds.h"

namespace sky_scene {

struct SceneSettings {
  engine::Camera camera;
  engine::Environment environment;
  engine::TonemapSettings tonemap;
  std::filesystem::path terrain;  // empty: no terrain
  float terrainDetail = 1.0f;     // scales the screen coverage that picks the terrain's levels of detail
  bool cloudShadows = true;       // the clouds' shadow map darkens the terrain's sunlight
  std::vector<vkclouds::CloudDesc> clouds;
  // Optional, one per cloud: the cloud whose simulation it shows (vkclouds::Context::addInstance); its own index
  // (or an empty list) for a simulation of its own. A cloud shows an earlier cloud's only.
  std::vector<uint32_t> densityOf;
  vkclouds::Quality quality = vkclouds::qualityPreset(vkclouds::QualityPreset::Medium);
};

// Host copies of a frame's intermediate results, when asked for.
struct FrameCapture {
  bool hdr = false;  // the linear HDR image before tonemapping
  std::vector<float> hdrPixels;  // RGBA, rows top to bottom
  // The tonemapped view (before the overlay) or the whole output (after it), as RGBA8 whatever the target's format.
  enum class Ldr { None, View, Output } ldr = Ldr::None;
  engine::Rgba8Image ldrImage;
};

// Drawn over the tonemapped output before it is presented (the window's panel): returns the output it wrote.
using Overlay = std::function<engine::ImageHandle(engine::RenderGraph& graph, engine::ImageHandle output)>;

class SkyRenderer {
 public:
  // Whether the clouds' warm-up shows a progress line on a terminal (the
  // sample does; a benchmark or test that has its own output does not).
  enum class WarmUpProgress { Quiet, OnTerminal };

  // Loads the terrain (printing the loader's warnings to stderr) and adds
  // the clouds to a vkclouds context on `context`'s device.
  SkyRenderer(engine::GpuContext& context, const SceneSettings& settings, VkFormat outputFormat,
              WarmUpProgress progress = WarmUpProgress::Quiet);

  // Records, submits and presents/reads back one frame. Returns false when
  // the target had nothing to draw to (minimised window).
  bool drawFrame(engine::FrameRecorder& recorder, engine::RenderTarget& target, const engine::Camera& camera,
                 double seconds, FrameCapture* capture = nullptr, const Overlay& overlay = {});

  uint64_t framesDrawn() const { return frames_; }
  // The scene it draws: the sun, sky, exposure and cloud shadows are read each frame; the clouds' and the
  // quality's entries mirror what was handed to clouds() (SceneEditor keeps them in step).
  SceneSettings& settings() { return settings_; }
  const SceneSettings& settings() const { return settings_; }
  vkclouds::Context& clouds() { return *clouds_; }
  const vkclouds::Context& clouds() const { return *clouds_; }
  const std::vector<vkclouds::CloudId>& cloudIds() const { return cloudIds_; }
  // Starts clouds[index]'s simulation again from settings().clouds[index] (vkclouds::Context::updateCloud),
  // and its instances (settings().densityOf) over the new one at their settings' placements.
  void restartCloud(uint32_t index);
  // GPU time of the clouds module's own passes over the frames drawn (inside the "clouds" pass).
  const engine::TimingStats& cloudStats() const { return cloudStats_; }
  // The clouds module's passes by kind in the frame before the one drawn last (the module keeps one frame in
  // flight: it reads a frame's timestamps as it records the next).
  const std::vector<engine::ScopeTime>& lastCloudTimes() const { return lastCloudTimes_; }

 private:
  engine::GpuContext& context_;
  SceneSettings settings_;
  engine::FrameUniformBuffer uniforms_;
  engine::SkyBackground sky_;
  engine::TerrainPass terrain_;
  engine::TonemapPass tonemap_;
  engine::TransientPool transients_;
  std::unique_ptr<engine::GpuMesh> terrainMesh_;
  std::unique_ptr<vkclouds::Context> clouds_;
  std::vector<vkclouds::CloudId> cloudIds_;
  engine::TimingStats cloudStats_;
  std::vector<engine::ScopeTime> lastCloudTimes_;
  engine::Buffer hdrReadback_, ldrReadback_;  // created on the first capture
  engine::ResourceState hdrReadbackState_, ldrReadbackState_;
  uint64_t frames_ = 0;
};

}  // namespace sky_scene
