#include "engine/gpu/device.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "engine/gpu/device_selection.h"
#include "engine/gpu/instance.h"
#include "engine/gpu/vk_check.h"

namespace engine {
namespace {

struct Evaluation {
  DeviceCandidate candidate;
  uint32_t queueFamily = 0;
};

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::optional<uint32_t> findQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i) {
    const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if ((families[i].queueFlags & needed) != needed) continue;
    if (surface != VK_NULL_HANDLE) {
      VkBool32 present = VK_FALSE;
      VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present));
      if (!present) continue;
    }
    return i;
  }
  return std::nullopt;
}

Evaluation evaluate(VkPhysicalDevice device, VkSurfaceKHR surface) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  Evaluation result;
  result.candidate.name = properties.deviceName;
  result.candidate.type = properties.deviceType;

  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
  if (properties.apiVersion >= VK_API_VERSION_1_3) vkGetPhysicalDeviceFeatures2(device, &features);
  const std::optional<uint32_t> family = findQueueFamily(device, surface);

  std::string& reason = result.candidate.unsuitableReason;
  if (properties.apiVersion < VK_API_VERSION_1_3)
    reason = "supports Vulkan " + std::to_string(VK_API_VERSION_MAJOR(properties.apiVersion)) + "." +
             std::to_string(VK_API_VERSION_MINOR(properties.apiVersion)) + ", 1.3 is required";
  else if (!features13.dynamicRendering || !features13.synchronization2 || !features13.maintenance4)
    reason = "lacks dynamicRendering, synchronization2 or maintenance4";
  else if (!features.features.shaderStorageImageWriteWithoutFormat)
    reason = "lacks shaderStorageImageWriteWithoutFormat";
  else if (!hasDeviceExtension(device, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME))
    reason = "lacks " VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME;
  else if (surface != VK_NULL_HANDLE && !hasDeviceExtension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
    reason = "lacks " VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  else if (!family)
    reason = surface != VK_NULL_HANDLE ? "has no graphics+compute queue that can present to the window"
                                       : "has no graphics+compute queue";
  else
    result.queueFamily = *family;
  return result;
}

}  // namespace

Device::Device(Instance& instance, const DeviceOptions& options) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance.get(), &count, nullptr));
  std::vector<VkPhysicalDevice> physicals(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance.get(), &count, physicals.data()));

  std::vector<Evaluation> evaluations;
  std::vector<DeviceCandidate> candidates;
  for (VkPhysicalDevice physical : physicals) {
    evaluations.push_back(evaluate(physical, options.surface));
    candidates.push_back(evaluations.back().candidate);
  }
  std::string wanted = options.preferredName;
  if (wanted.empty()) {
    if (const char* env = std::getenv("VKCLOUDS_DEVICE")) wanted = env;
  }
  const std::size_t chosen = chooseDevice(candidates, wanted);
  physical_ = physicals[chosen];
  queueFamily_ = evaluations[chosen].queueFamily;
  vkGetPhysicalDeviceProperties(physical_, &properties_);

  uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
  timestampValidBits_ = families[queueFamily_].timestampValidBits;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  extensions_ = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  if (options.surface != VK_NULL_HANDLE) extensions_.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

  enabled13_.dynamicRendering = VK_TRUE;
  enabled13_.synchronization2 = VK_TRUE;
  enabled13_.maintenance4 = VK_TRUE;  // glslang emits LocalSizeId for local_size_x_id under Vulkan 1.3
  // Lets one shader write storage images of several formats (r16f, r32f).
  enabledFeatures_.features.shaderStorageImageWriteWithoutFormat = VK_TRUE;

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enabledFeatures_};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions_.size());
  info.ppEnabledExtensionNames = extensions_.data();
  VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

  // Push descriptors: this device always enables VK_KHR_push_descriptor (extensions_ above).
  functions_ = loadDeviceFunctions(vkGetInstanceProcAddr, instance.get(), device_, /*pushDescriptors=*/true,
                                   instance.debugUtilsEnabled());
}

Device::~Device() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
  }
}

}  // namespace engine
