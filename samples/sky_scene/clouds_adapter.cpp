#include "samples/sky_scene/clouds_adapter.h"

#include <algorithm>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "engine/core/input_error.h"
#include "engine/gpu/device.h"
#include "engine/graph/access.h"
#include "engine/passes/frame_uniforms.h"

namespace sky_scene {
namespace {

vkclouds::Vec3 vec3Of(const glm::vec3& v) { return {v.x, v.y, v.z}; }

vkclouds::TargetImage targetOf(const engine::PassResources& r, engine::ImageHandle image, engine::Access access) {
  const engine::AccessInfo& info = engine::accessInfo(access);
  const engine::ImageDesc& desc = r.imageDesc(image);
  vkclouds::TargetImage target;
  target.image = r.image(image);
  target.view = r.view(image);
  target.format = desc.format;
  target.usage = desc.usage;
  target.width = desc.extent.width;
  target.height = desc.extent.height;
  // The graph's barrier before this pass already waited; the module's own first barrier only orders after it.
  target.layoutBefore = target.layoutAfter = info.layout;
  target.stagesBefore = target.stagesAfter = info.stages;
  target.accessBefore = info.writes ? info.accesses : 0;
  target.accessAfter = info.accesses;
  return target;
}

}  // namespace

void throwOnError(const vkclouds::Error& error, const std::string& where) {
  if (!error) return;
  const std::string message = where.empty() ? error.message() : where + ": " + error.message();
  if (error.code == vkclouds::ErrorCode::InvalidArgument) throw engine::InputError(message);
  throw std::runtime_error(message);
}

vkclouds::HostDevice hostDeviceOf(const engine::GpuContext& context) {
  if (!context.ownedDevice()) throw std::logic_error("hostDeviceOf: the context borrows its device; lend the original");
  vkclouds::HostDevice host;
  host.instance = context.instance();
  host.physicalDevice = context.physicalDevice();
  host.device = context.device();
  host.queueFamily = context.queueFamily();
  host.queue = context.queue();
  host.getInstanceProcAddr = vkGetInstanceProcAddr;
  host.apiVersion = VK_API_VERSION_1_3;
  host.enabledFeatures = context.ownedDevice()->enabledFeatureChain();
  host.enabledExtensions = context.ownedDevice()->enabledExtensions();
  host.debugUtilsEnabled = context.functions().cmdBeginDebugUtilsLabel != nullptr;  // loaded only when enabled
  return host;
}

vkclouds::View viewOf(const engine::Camera& camera, const engine::Environment& environment, VkExtent2D extent,
                      uint64_t frameIndex) {
  vkclouds::View view;
  const glm::mat4 viewMatrix = camera.view(), projection = camera.projection(engine::aspectOf(extent));
  std::copy_n(glm::value_ptr(viewMatrix), 16, view.view);
  std::copy_n(glm::value_ptr(projection), 16, view.projection);
  view.cameraPosition = vec3Of(camera.position);
  view.depth = vkclouds::DepthDirection::Reversed;
  view.infiniteFar = true;
  const glm::vec3 sun = environment.sunDirection();
  view.sunDirection = vec3Of(sun);
  // Our sky model: below the horizon the sun's light fades out and the sky dims to 8%.
  const float daylight = glm::smoothstep(-0.05f, 0.05f, sun.y), skyLight = glm::smoothstep(-0.12f, 0.08f, sun.y);
  view.sunRadiance = vec3Of(environment.sunRadiance() * daylight);
  view.ambientRadiance = vec3Of(0.5f * (environment.skyZenith + environment.skyHorizon) * glm::mix(0.08f, 1.0f, daylight));
  view.hazeDensity = environment.fogDensity;
  view.hazeHeightFalloff = environment.fogHeightFalloff;
  view.hazeZenith = vec3Of(environment.skyZenith * glm::mix(0.08f, 1.0f, skyLight));
  view.hazeHorizon = vec3Of(environment.skyHorizon * glm::mix(0.08f, 1.0f, skyLight));
  view.frameIndex = frameIndex;
  return view;
}

engine::ImageHandle addCloudsPass(engine::RenderGraph& graph, vkclouds::Context& clouds, engine::ImageHandle hdr,
                                  engine::ImageHandle depth, const vkclouds::View& view) {
  struct Data {
    engine::ImageHandle hdr, depth;
  };
  return graph.addPass<Data>(
      kCloudsScope,
      [&](engine::PassBuilder& b, Data& d) {
        d.depth = b.read(depth, engine::Access::FragmentSampled);
        d.hdr = b.write(hdr, engine::Access::ColorAttachmentByPass);
      },
      [&clouds, view](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        const vkclouds::Targets targets{targetOf(r, d.hdr, engine::Access::ColorAttachmentByPass),
                                        targetOf(r, d.depth, engine::Access::FragmentSampled)};
        throwOnError(clouds.record(cmd, view, targets));
      }).hdr;
}

engine::ImageHandle importShadowMap(engine::RenderGraph& graph, const vkclouds::ShadowMap& map, engine::ResourceState& state) {
  // The module's last barrier made it visible to these stages' sampled reads: the graph adds none before the terrain.
  state = {};
  state.layout = map.layout;
  state.visibleStages = map.stages;
  state.visibleAccesses = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
  engine::ImportedImage imported;
  imported.image = map.image;
  imported.view = map.view;
  imported.desc = engine::ImageDesc::image2D(map.size, map.size, map.format, VK_IMAGE_USAGE_SAMPLED_BIT);
  imported.state = &state;
  return graph.importImage("cloud shadow map", imported);
}

}  // namespace sky_scene
