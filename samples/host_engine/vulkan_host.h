#pragma once
// "Someone else's engine": its own Vulkan instance, device, queue, memory and
// images, written with plain Vulkan and none of vkclouds' engine. It creates
// the device with what vkclouds::Context::requirements() lists and says so
// in the HostDevice it lends the clouds module.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "vkclouds/vkclouds.h"

namespace host {

// Throws std::runtime_error naming the call when a Vulkan call fails.
void check(VkResult result, const char* call);

struct HostImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
};

class VulkanHost {
 public:
  explicit VulkanHost(bool validation);
  ~VulkanHost();
  VulkanHost(const VulkanHost&) = delete;
  VulkanHost& operator=(const VulkanHost&) = delete;

  vkclouds::HostDevice hostDevice() const;
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  VkCommandPool commandPool() const { return pool_; }
  const std::string& deviceName() const { return deviceName_; }
  uint32_t validationMessages() const { return validationMessages_; }

  HostImage createImage(uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage);
  void destroyImage(HostImage& image);
  // A host-visible buffer for reading an image back.
  VkBuffer createReadback(VkDeviceSize bytes, VkDeviceMemory& memory, void*& mapped);

 private:
  uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::string deviceName_;
  uint32_t validationMessages_ = 0;
  // What vkCreateDevice was given, kept for HostDevice.
  VkPhysicalDeviceVulkan13Features features13_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13_};
  std::vector<const char*> extensions_{VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
};

}  // namespace host
