#pragma once
// GpuContext: instance, device, memory and the helpers every module needs
// (debug names, one-off submissions). Created once; everything GPU-side
// borrows it by reference.
#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/gpu/device.h"
#include "engine/gpu/device_handle.h"
#include "engine/gpu/instance.h"
#include "engine/gpu/memory.h"

namespace engine {

struct GpuContextOptions {
  bool validation = false;
  std::string deviceName;                     // see DeviceOptions::preferredName
  std::vector<std::string> instanceExtensions;  // e.g. for a window surface
  // Creates the surface the device must present to; none for headless use.
  std::function<VkSurfaceKHR(VkInstance)> createSurface;
  std::shared_ptr<ValidationLog> validationLog;  // optional, see InstanceOptions::log
};

// Validation is on when VKCLOUDS_VALIDATION=1, or by default in debug builds.
bool validationRequestedByEnvironment();

class GpuContext {
 public:
  explicit GpuContext(const GpuContextOptions& options);
  ~GpuContext();
  GpuContext(const GpuContext&) = delete;
  GpuContext& operator=(const GpuContext&) = delete;

  VkInstance instance() const { return instance_->get(); }
  VkDevice device() const { return device_->get(); }
  VkPhysicalDevice physicalDevice() const { return device_->physical(); }
  VkQueue queue() const { return device_->queue(); }
  uint32_t queueFamily() const { return device_->queueFamily(); }
  VkSurfaceKHR surface() const { return surface_; }
  const Device& gpu() const { return *device_; }
  const VkPhysicalDeviceLimits& limits() const { return device_->limits(); }
  const DeviceFunctions& functions() const { return device_->functions(); }
  MemoryAllocator& memory() { return *memory_; }
  ValidationLog& validationLog() { return instance_->validationLog(); }
  bool validationEnabled() const { return instance_->validationEnabled(); }

  // Names an object for validation messages and RenderDoc.
  void setDebugName(VkObjectType type, uint64_t handle, std::string_view name) const;
  template <typename Handle>
  void setDebugName(Handle handle, VkObjectType type, std::string_view name) const {
    setDebugName(type, reinterpret_cast<uint64_t>(handle), name);
  }

  // Records `record` into a fresh command buffer, submits it and waits.
  // For uploads and readbacks outside the frame loop.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

  // Commands from one pool, for callers that keep their own buffers.

 private:
  std::unique_ptr<Instance> instance_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  std::unique_ptr<Device> device_;
  std::unique_ptr<MemoryAllocator> memory_;
  DeviceHandle<VkCommandPool> commandPool_;
  DeviceHandle<VkFence> immediateFence_;
};

// A debug label around the commands recorded during its lifetime.
class ScopedLabel {
 public:
  ScopedLabel(const GpuContext& context, VkCommandBuffer cmd, std::string_view name);
  ~ScopedLabel();
  ScopedLabel(const ScopedLabel&) = delete;
  ScopedLabel& operator=(const ScopedLabel&) = delete;

 private:
  const GpuContext& context_;
  VkCommandBuffer cmd_;
};

}  // namespace engine
