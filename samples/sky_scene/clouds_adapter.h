#pragma once
// Our engine's side of the vkclouds API, as any host writes it: the device it
// lends the module, the camera and environment as a vkclouds::View, and one
// render-graph pass that records the module (the graph declares its write of
// the HDR image and its read of the depth).
#include <string>

#include "engine/gpu/context.h"
#include "engine/graph/render_graph.h"
#include "engine/scene/camera.h"
#include "engine/scene/environment.h"
#include "vkclouds/vkclouds.h"

namespace sky_scene {

// Invalid arguments become engine::InputError (the samples exit with 2), anything else std::runtime_error.
void throwOnError(const vkclouds::Error& error, const std::string& where = {});

vkclouds::HostDevice hostDeviceOf(const engine::GpuContext& context);

// Reversed Z with an infinite far plane, the sun and sky light of our sky model (daylight fading included).
vkclouds::View viewOf(const engine::Camera& camera, const engine::Environment& environment, VkExtent2D extent,
                      uint64_t frameIndex);

// The engine timer scopes that hold the cloud module's GPU work: its pass in the graph ("clouds") and, with
// cloud shadows on, the steps, light updates and shadow map recorded before the graph (SkyRenderer::drawFrame).
inline constexpr const char* kCloudsScope = "clouds";
inline constexpr const char* kCloudWorkScope = "cloud work and shadows";
inline bool isCloudsScope(const std::string& name) { return name == kCloudsScope || name == kCloudWorkScope; }

// The clouds over `hdr` (kHdrFormat, drawn) with the scene's `depth` (kDepthFormat).
[[nodiscard]] engine::ImageHandle addCloudsPass(engine::RenderGraph& graph, vkclouds::Context& clouds,
                                                engine::ImageHandle hdr, engine::ImageHandle depth,
                                                const vkclouds::View& view);

// The module's shadow map (recorded into this frame's command buffer before the graph runs) as an image of the
// graph, readable by the terrain's shaders; `state` lives as long as the graph.
engine::ImageHandle importShadowMap(engine::RenderGraph& graph, const vkclouds::ShadowMap& map, engine::ResourceState& state);

}  // namespace sky_scene
