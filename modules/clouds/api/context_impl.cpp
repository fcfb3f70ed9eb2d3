#include "modules/clouds/api/context_impl.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "engine/core/input_error.h"
#include "modules/clouds/api/api_errors.h"
#include "modules/clouds/api/conversion.h"
#include "modules/clouds/api/device_requirements.h"
#include "modules/clouds/api/host_targets.h"

namespace clouds::api {

std::vector<vkclouds::PassTime> passTimesByKind(const std::vector<engine::ScopeTime>& scopes) {
  std::vector<vkclouds::PassTime> kinds;
  for (const engine::ScopeTime& scope : scopes) {
    std::string kind = scope.name;
    // Per-cloud passes are named "cloud <id> <kind>" (Context::Impl::makeCloud).
    if (kind.rfind("cloud ", 0) == 0) {
      const std::size_t digits = kind.find_first_not_of("0123456789", 6);
      if (digits > 6 && digits != std::string::npos && kind[digits] == ' ') kind.erase(0, digits + 1);
    }
    auto found = std::find_if(kinds.begin(), kinds.end(), [&](const vkclouds::PassTime& t) { return t.name == kind; });
    if (found == kinds.end()) found = kinds.insert(kinds.end(), {kind, 0.0, 0});
    found->milliseconds += scope.milliseconds;
    ++found->count;
  }
  return kinds;
}

void DeferredRelease::collect(uint64_t recordedFrames, uint32_t framesInFlight) {
  std::erase_if(pending_, [&](const Entry& e) { return recordedFrames >= e.retiredAt + framesInFlight; });
}

namespace {
// Timestamped scopes per frame: a few passes per cloud (step, smoothing, support, uploads, light) and the march.
constexpr uint32_t kTimedScopes = 512;
// Clusters of interpenetrating clouds marched together per frame; more are drawn cloud by cloud.
constexpr uint32_t kClusters = 64;
}  // namespace

FrameSlot::FrameSlot(engine::GpuContext& gpu)
    : transients(gpu),
      viewUniforms(gpu, {sizeof(shared::CloudViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, engine::MemoryUsage::HostUpload},
                   "cloud view uniforms"),
      clusters(gpu, kClusters),
      tinyDraws(gpu, clouds::TinyCloudAtlas::kMaxSlots, "tiny cloud draws"),
      tinyShadows(gpu, clouds::TinyCloudAtlas::kMaxSlots, "tiny cloud shadow draws"),
      timer(gpu, kTimedScopes) {}

}  // namespace clouds::api

namespace vkclouds {

Context::Impl::Impl(const ContextDesc& contextDesc, const clouds::CloudQuality& cloudQuality)
    : desc(contextDesc), quality(cloudQuality) {
  const HostDevice& host = desc.device;
  const bool pushDescriptors = clouds::api::hasExtension(host, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
  gpu = std::make_unique<engine::GpuContext>(engine::BorrowedDevice{host.instance, host.physicalDevice, host.device,
                                                                    host.queueFamily, host.queue, host.getInstanceProcAddr,
                                                                    host.debugUtilsEnabled, pushDescriptors, host.allocator});
  renderer = std::make_unique<clouds::CloudsRenderer>(*gpu);
  temporal = std::make_unique<clouds::CloudTemporal>(*gpu);
  shadows = std::make_unique<clouds::CloudShadowPass>(*gpu);
  tinyAtlas = std::make_unique<clouds::TinyCloudAtlas>(*gpu);
  for (uint32_t i = 0; i < desc.framesInFlight; ++i) slots.push_back(std::make_unique<clouds::api::FrameSlot>(*gpu));
}

void Context::Impl::message(Severity severity, const std::string& text) const {
  if (desc.onMessage) desc.onMessage(desc.messageUser, severity, text.c_str());
}

clouds::api::CloudEntry& Context::Impl::cloud(CloudId id, const char* what) {
  auto found = cloudsById.find(id.value);
  if (found == cloudsById.end())
    throw clouds::api::UsageError(std::string(what) + ": cloud id " + std::to_string(id.value) +
                                  (id.value != 0 && id.value < nextId ? " was removed" : " was never added"));
  return found->second;
}

std::shared_ptr<clouds::CloudInstance> Context::Impl::makeCloud(const CloudDesc& cloudDesc, uint64_t id) {
  const clouds::CloudDescription description = clouds::api::toModule(cloudDesc);
  const clouds::GridSize grid = description.staticDensity ? description.staticDensity->grid : description.simulation.ca.size;
  const uint32_t maxSide = gpu->limits().maxImageDimension3D;
  if (grid.x > maxSide || grid.y > maxSide || grid.z > maxSide)
    throw clouds::api::MissingFeatureError("a " + grid.text() + " grid exceeds the device's 3D images (" +
                                           std::to_string(maxSide) + " texels a side at most)");
  // A static density that the device cannot hold is refused by StaticDensity; a simulation by checkDeviceHolds.
  // Clouds of one rate step on different frames: the golden ratio spreads any number of phases evenly.
  const double phase = std::fmod(static_cast<double>(id - 1) * 0.6180339887498949, 1.0);
  return std::make_shared<clouds::CloudInstance>(*gpu, renderer->pipelines(), description, quality,
                                                 "cloud " + std::to_string(id), phase);
}

clouds::api::FrameSlot& Context::Impl::beginFrame(VkCommandBuffer cmd) {
  const auto slotIndex = static_cast<uint32_t>(recordedFrames % slots.size());
  clouds::api::FrameSlot& slot = *slots[slotIndex];
  if (begunFrame == recordedFrames) return slot;
  begunFrame = recordedFrames;
  // Descriptor sets of this slot's last frame (without push descriptors) are free again: that frame finished.
  gpu->descriptorArena().reset(slotIndex);
  gpu->descriptorArena().select(slotIndex);
  // The host waited for this slot's previous frame before reusing it (framesInFlight), so its timestamps are ready.
  if (slot.timed) lastTimes = clouds::api::passTimesByKind(slot.timer.collect());
  slot.timer.reset(cmd);
  slot.timed = slot.timer.supported();
  return slot;
}

void Context::Impl::record(VkCommandBuffer cmd, const View& publicView, const Targets& targets) {
  if (cmd == VK_NULL_HANDLE) throw engine::InputError("the command buffer is null");
  const clouds::CloudView view = clouds::api::toModule(publicView);
  clouds::api::checkTargets(*gpu, targets);
  clouds::api::FrameSlot& slot = beginFrame(cmd);
  viewportWidth = targets.color.width;
  viewportHeight = targets.color.height;
  engine::RenderGraph graph;
  engine::ResourceState colorState, depthState;
  const clouds::api::ImportedTargets imported = clouds::api::importTargets(graph, targets, colorState, depthState);
  const clouds::api::FrameClouds frame = addCloudPasses(graph, view);

  // The render scale by the pixels the clouds in view cover; the march's pattern for it.
  const VkExtent2D extent{targets.color.width, targets.color.height};
  const VkRect2D covered = clouds::coveredRect(frame.visible, view.viewProjection(), extent);
  clouds::CloudQuality thisFrame = quality;
  thisFrame.renderScale =
      renderScale.thisFrame(quality, uint64_t{covered.extent.width} * covered.extent.height);
  clouds::shared::CloudViewUniforms uniforms = clouds::viewUniformsOf(view);
  const VkExtent2D marched = clouds::CloudsRenderer::marchResolution(extent, thisFrame);
  uniforms.marchPixels = temporal->marchPixels(temporal->thisFrame(quality.temporal, marched));
  std::memcpy(slot.viewUniforms.mapped(), &uniforms, sizeof(uniforms));
  const clouds::TinyCloudInputs tiny{frame.tinyAtlas, tinyAtlas->sampler(), &slot.tinyDraws};
  // The passes write the imported colour image, so the graph keeps them; its final barriers hand both targets back.
  renderer->add(graph, imported.color, imported.depth, frame.visible,
                {slot.viewUniforms.get(), &slot.clusters, temporal.get(), view, thisFrame, &tiny});
  if (std::shared_ptr<void> replaced = temporal->takeReplaced()) retired.add(retireStamp(), std::move(replaced));  // frames in flight may read it
  graph.execute({*gpu, cmd, slot.transients, slot.timer.supported() ? &slot.timer : nullptr});
  endFrame();
}

void Context::Impl::endFrame() {
  ++recordedFrames;
  shadowsOpen = false;
  retired.collect(recordedFrames, desc.framesInFlight);
}

}  // namespace vkclouds
