#pragma once
// The logical device: one queue that does graphics, compute and transfer
// (and presents when a surface is given), Vulkan 1.3 with dynamic rendering,
// synchronization2 and push descriptors.
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace engine {

class Instance;

struct DeviceOptions {
  // Case-insensitive part of the device name; empty: $VKCLOUDS_DEVICE, then the best device.
  std::string preferredName;
  // When set, the device must be able to present to it (and gets VK_KHR_swapchain).
  VkSurfaceKHR surface = VK_NULL_HANDLE;
};

// Extension and debug entry points, loaded once.
struct DeviceFunctions {
  PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;
  PFN_vkSetDebugUtilsObjectNameEXT setDebugUtilsObjectName = nullptr;  // null without VK_EXT_debug_utils
  PFN_vkCmdBeginDebugUtilsLabelEXT cmdBeginDebugUtilsLabel = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT cmdEndDebugUtilsLabel = nullptr;
};

// Loads the entry points above through `getInstanceProcAddr`: push descriptors
// only when the device has VK_KHR_push_descriptor enabled, the debug ones only
// when the instance has VK_EXT_debug_utils.
DeviceFunctions loadDeviceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance, VkDevice device,
                                    bool pushDescriptors, bool debugUtils);

class Device {
 public:
  Device(Instance& instance, const DeviceOptions& options);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkDevice get() const { return device_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
  std::string name() const { return properties_.deviceName; }
  // Zero when the queue cannot write timestamps.
  uint32_t timestampValidBits() const { return timestampValidBits_; }
  const DeviceFunctions& functions() const { return functions_; }
  // What vkCreateDevice was given: the feature chain (a VkPhysicalDeviceFeatures2) and the extensions.
  const void* enabledFeatureChain() const { return &enabledFeatures_; }
  const std::vector<const char*>& enabledExtensions() const { return extensions_; }

 private:
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  uint32_t timestampValidBits_ = 0;
  VkPhysicalDeviceProperties properties_{};
  DeviceFunctions functions_;
  VkPhysicalDeviceVulkan13Features enabled13_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 enabledFeatures_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &enabled13_};
  std::vector<const char*> extensions_;
};

}  // namespace engine
