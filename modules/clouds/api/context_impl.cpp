#include "modules/clouds/api/context_impl.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "engine/core/input_error.h"
#include "modules/clouds/api/api_errors.h"
#include "modules/clouds/api/conversion.h"
#include "modules/clouds/api/device_requirements.h"
#include "modules/clouds/api/host_targets.h"

namespace clouds::api {

void DeferredRelease::collect(uint64_t recordedFrames, uint32_t framesInFlight) {
  std::erase_if(pending_, [&](const Entry& e) { return recordedFrames >= e.retiredAt + framesInFlight; });
}

namespace {
// Timestamped scopes per frame: a few passes per cloud (step, smoothing, support, uploads, light) and the march.
constexpr uint32_t kTimedScopes = 512;
}  // namespace

FrameSlot::FrameSlot(engine::GpuContext& gpu)
    : transients(gpu),
      viewUniforms(gpu, {sizeof(shared::CloudViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, engine::MemoryUsage::HostUpload},
                   "cloud view uniforms"),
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
  return std::make_shared<clouds::CloudInstance>(*gpu, renderer->pipelines(), description, quality,
                                                 "cloud " + std::to_string(id));
}

void Context::Impl::record(VkCommandBuffer cmd, const View& publicView, const Targets& targets) {
  if (cmd == VK_NULL_HANDLE) throw engine::InputError("the command buffer is null");
  const clouds::CloudView view = clouds::api::toModule(publicView);
  clouds::api::checkTargets(*gpu, targets);
  const auto slotIndex = static_cast<uint32_t>(recordedFrames % slots.size());
  clouds::api::FrameSlot& slot = *slots[slotIndex];
  // Descriptor sets of this slot's last frame (without push descriptors) are free again: that frame finished.
  gpu->descriptorArena().reset(slotIndex);
  gpu->descriptorArena().select(slotIndex);

  // The host waited for this slot's previous frame before reusing it (framesInFlight), so its timestamps are ready.
  if (slot.timed) {
    lastTimes.clear();
    for (const engine::ScopeTime& scope : slot.timer.collect()) lastTimes.push_back({scope.name, scope.milliseconds});
  }
  slot.timer.reset(cmd);
  slot.timed = slot.timer.supported();
  const clouds::shared::CloudViewUniforms uniforms = clouds::viewUniformsOf(view);
  std::memcpy(slot.viewUniforms.mapped(), &uniforms, sizeof(uniforms));

  engine::RenderGraph graph;
  engine::ResourceState colorState, depthState;
  const clouds::api::ImportedTargets imported = clouds::api::importTargets(graph, targets, colorState, depthState);
  std::vector<clouds::CloudFrame> frames;
  for (auto& [id, entry] : cloudsById)
    frames.push_back(entry.instance->addPasses(graph, std::max(0.0, seconds - entry.addedAt), view.sunDirection));
  // The passes write the imported colour image, so the graph keeps them; its final barriers hand both targets back.
  renderer->add(graph, imported.color, imported.depth, frames, {slot.viewUniforms.get(), view, quality});
  graph.execute({*gpu, cmd, slot.transients, slot.timer.supported() ? &slot.timer : nullptr});
  ++recordedFrames;
  retired.collect(recordedFrames, desc.framesInFlight);
}

}  // namespace vkclouds
