#pragma once
// GpuContext: instance, device, memory and the helpers every module needs
// (debug names, one-off submissions). Created once; everything GPU-side
// borrows it by reference. It either creates its own instance and device
// (the engine's samples) or borrows a host engine's (BorrowedDevice).
#include <vulkan/vulkan.h>

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/gpu/descriptor_arena.h"
#include "engine/gpu/device.h"
#include "engine/gpu/device_handle.h"
#include "engine/gpu/instance.h"
#include "engine/gpu/memory.h"
#include "engine/gpu/vulkan_functions.h"

namespace engine {

struct GpuContextOptions {
  bool validation = false;
  std::string deviceName;                     // see DeviceOptions::preferredName
  std::vector<std::string> instanceExtensions;  // e.g. for a window surface
  // Creates the surface the device must present to; none for headless use.
  std::function<VkSurfaceKHR(VkInstance)> createSurface;
  std::shared_ptr<ValidationLog> validationLog;  // optional, see InstanceOptions::log
};

// A host's instance and device, which the context uses but never destroys.
// The device must have Vulkan 1.3 with dynamicRendering, synchronization2 and
// maintenance4 (the caller checks).
struct BorrowedDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkQueue queue = VK_NULL_HANDLE;
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;  // loads every command the context calls
  bool debugUtils = false;  // VK_EXT_debug_utils is enabled on the instance: objects get names, passes labels
  bool pushDescriptors = false;  // VK_KHR_push_descriptor is enabled; else descriptor sets come from pools
  const VkAllocationCallbacks* allocator = nullptr;  // for every object and allocation the context makes
};

// Validation is on when VKCLOUDS_VALIDATION=1, or by default in debug builds.
bool validationRequestedByEnvironment();

class GpuContext;
// For programs at their end: prints "validation: N error(s), M warning(s)" when validation is on and returns
// the exit code that calls for (1 when the layers said anything, else 0), so a run with --validation fails on it.
int reportValidation(GpuContext& context, std::ostream& out);

class GpuContext {
 public:
  // Creates an instance and a device through the Vulkan loader (context_owned.cpp).
  explicit GpuContext(const GpuContextOptions& options);
  // Uses a host's; every command goes through borrowed.getInstanceProcAddr.
  explicit GpuContext(const BorrowedDevice& borrowed);
  ~GpuContext();
  GpuContext(const GpuContext&) = delete;
  GpuContext& operator=(const GpuContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkDevice device() const { return device_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  VkSurfaceKHR surface() const { return surface_; }
  // The host's allocation callbacks (null: the driver's): every vkCreate, vkDestroy and vkAllocateMemory passes them.
  const VkAllocationCallbacks* allocator() const { return allocator_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
  // The device's features for `format`, asked of the driver once per format (callers check formats every frame).
  const VkFormatProperties& formatProperties(VkFormat format) const;
  std::string deviceName() const { return properties_.deviceName; }
  uint32_t timestampValidBits() const { return timestampValidBits_; }  // 0: the queue writes no timestamps
  const DeviceFunctions& functions() const { return functions_; }
  // The core commands, loaded through the instance's vkGetInstanceProcAddr (the host's for a borrowed device).
  const VulkanFunctions& vk() const { return vk_; }
  // The device's own creation (null and empty for a borrowed device): what a module is told was enabled.
  const Device* ownedDevice() const { return ownedDevice_; }
  // Pipelines take push descriptors when the device has them, else sets from this arena (DescriptorWriter).
  bool pushDescriptors() const { return functions_.cmdPushDescriptorSet != nullptr; }
  DescriptorArena& descriptorArena() const { return *descriptorArena_; }
  MemoryAllocator& memory() { return *memory_; }
  const MemoryAllocator& memory() const { return *memory_; }
  // What the validation layers said; always empty for a borrowed device (the host's layers report to the host).
  ValidationLog& validationLog() { return *validationLog_; }
  bool validationEnabled() const { return ownedInstance_ && ownedInstance_->validationEnabled(); }

  // Names an object for validation messages and RenderDoc.
  void setDebugName(VkObjectType type, uint64_t handle, std::string_view name) const;
  template <typename Handle>
  void setDebugName(Handle handle, VkObjectType type, std::string_view name) const {
    setDebugName(type, reinterpret_cast<uint64_t>(handle), name);
  }

  // Records `record` into a fresh command buffer, submits it and waits.
  // For uploads and readbacks outside the frame loop.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record);


 private:
  // What both constructors do once the device exists.
  void finishSetup();

  // The instance, surface and device this context created (none for a borrowed device), type-erased so
  // that a borrowing context never refers to the loader-linked code that made them; destroyed last.
  std::shared_ptr<void> owned_;
  const Instance* ownedInstance_ = nullptr;  // in owned_
  const Device* ownedDevice_ = nullptr;      // in owned_
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  const VkAllocationCallbacks* allocator_ = nullptr;
  VkPhysicalDeviceProperties properties_{};
  uint32_t timestampValidBits_ = 0;
  DeviceFunctions functions_;
  VulkanFunctions vk_;
  std::shared_ptr<ValidationLog> validationLog_;
  mutable std::map<VkFormat, VkFormatProperties> formatProperties_;  // a cache: filling it changes no observable state
  std::unique_ptr<MemoryAllocator> memory_;
  std::unique_ptr<DescriptorArena> descriptorArena_;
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
