#include "modules/clouds/api/device_requirements.h"

#include <cstring>
#include <utility>

#include "engine/gpu/vulkan_functions.h"

namespace clouds::api {
namespace {

struct FormatNeed {
  VkFormat format;
  const char* name;
  bool image;  // optimal-tiling image features, else buffer features
  VkFormatFeatureFlags features;
  const char* why;
};

// Every format the module creates, with what it does with it.
constexpr FormatNeed kFormats[] = {
    {VK_FORMAT_R16G16_SFLOAT, "VK_FORMAT_R16G16_SFLOAT", true,
     VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT, "density pairs, filtered"},
    {VK_FORMAT_R32G32_SFLOAT, "VK_FORMAT_R32G32_SFLOAT", true,
     VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT, "float density pairs, filtered"},
    {VK_FORMAT_R32G32B32A32_SFLOAT, "VK_FORMAT_R32G32B32A32_SFLOAT", true,
     VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT,
     "light volumes, written by the light rays and the visibility, and filtered"},
    {VK_FORMAT_R16G16B16A16_SFLOAT, "VK_FORMAT_R16G16B16A16_SFLOAT", true,
     VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
         VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT,
     "the half-resolution cloud image, and the tiny clouds' atlas (written by its copies and filtered)"},
    {VK_FORMAT_R16_SFLOAT, "VK_FORMAT_R16_SFLOAT", true,
     VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
         VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
     "the shadow map, blended into and filtered"},
    {VK_FORMAT_R32_UINT, "VK_FORMAT_R32_UINT", false, VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT, "state and brick texel views"},
    {VK_FORMAT_R32_SFLOAT, "VK_FORMAT_R32_SFLOAT", false, VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT, "kernel weight texel views"},
    {VK_FORMAT_R32G32B32A32_SFLOAT, "VK_FORMAT_R32G32B32A32_SFLOAT", false, VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT,
     "light texel views"},
    {VK_FORMAT_R32G32B32A32_UINT, "VK_FORMAT_R32G32B32A32_UINT", false, VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT,
     "state texel views"},
};

// The features the host says it enabled, gathered from its VkDeviceCreateInfo pNext chain.
struct EnabledFeatures {
  bool dynamicRendering = false, synchronization2 = false, maintenance4 = false;
  bool storageImageWriteWithoutFormat = false;
};

EnabledFeatures enabledFeatures(const void* chain) {
  EnabledFeatures enabled;
  for (auto* node = static_cast<const VkBaseInStructure*>(chain); node != nullptr; node = node->pNext) {
    switch (node->sType) {
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2:
        enabled.storageImageWriteWithoutFormat |=
            reinterpret_cast<const VkPhysicalDeviceFeatures2*>(node)->features.shaderStorageImageWriteWithoutFormat == VK_TRUE;
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES: {
        const auto* f = reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(node);
        enabled.dynamicRendering |= f->dynamicRendering == VK_TRUE;
        enabled.synchronization2 |= f->synchronization2 == VK_TRUE;
        enabled.maintenance4 |= f->maintenance4 == VK_TRUE;
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES:
        enabled.dynamicRendering |= reinterpret_cast<const VkPhysicalDeviceDynamicRenderingFeatures*>(node)->dynamicRendering == VK_TRUE;
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES:
        enabled.synchronization2 |= reinterpret_cast<const VkPhysicalDeviceSynchronization2Features*>(node)->synchronization2 == VK_TRUE;
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES:
        enabled.maintenance4 |= reinterpret_cast<const VkPhysicalDeviceMaintenance4Features*>(node)->maintenance4 == VK_TRUE;
        break;
      default:
        break;
    }
  }
  return enabled;
}

std::string versionText(uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version));
}

}  // namespace

std::vector<std::string> deviceRequirements() {
  std::vector<std::string> lines = {
      "Vulkan 1.3 (instance apiVersion and physical device)",
      "a queue family with graphics and compute (HostDevice::queueFamily)",
      "VkPhysicalDeviceVulkan13Features::dynamicRendering enabled",
      "VkPhysicalDeviceVulkan13Features::synchronization2 enabled",
      "VkPhysicalDeviceVulkan13Features::maintenance4 enabled",
      "VkPhysicalDeviceFeatures::shaderStorageImageWriteWithoutFormat enabled (in a VkPhysicalDeviceFeatures2 of the chain)",
      "optional: device extension " VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME " (used when enabled, else descriptor pools)",
  };
  for (const FormatNeed& need : kFormats) lines.push_back(std::string(need.name) + " for " + need.why);
  return lines;
}

std::vector<std::string> missingRequirements(const vkclouds::HostDevice& host) {
  std::vector<std::string> missing;
  if (host.instance == VK_NULL_HANDLE) missing.emplace_back("HostDevice::instance is null");
  if (host.physicalDevice == VK_NULL_HANDLE) missing.emplace_back("HostDevice::physicalDevice is null");
  if (host.device == VK_NULL_HANDLE) missing.emplace_back("HostDevice::device is null");
  if (host.queue == VK_NULL_HANDLE) missing.emplace_back("HostDevice::queue is null");
  if (host.getInstanceProcAddr == nullptr) missing.emplace_back("HostDevice::getInstanceProcAddr is null");
  if (host.physicalDevice == VK_NULL_HANDLE || host.instance == VK_NULL_HANDLE || host.getInstanceProcAddr == nullptr)
    return missing;
  const engine::VulkanFunctions vk = engine::VulkanFunctions::forInstance(host.getInstanceProcAddr, host.instance);

  if (host.apiVersion < VK_API_VERSION_1_3)
    missing.push_back("Vulkan 1.3: the instance was created for " + versionText(host.apiVersion));
  VkPhysicalDeviceProperties properties;
  vk.GetPhysicalDeviceProperties(host.physicalDevice, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3)
    missing.push_back("Vulkan 1.3: the device supports " + versionText(properties.apiVersion));

  uint32_t familyCount = 0;
  vk.GetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vk.GetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &familyCount, families.data());
  const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  if (host.queueFamily >= familyCount)
    missing.push_back("queue family " + std::to_string(host.queueFamily) + ": the device has " + std::to_string(familyCount));
  else if ((families[host.queueFamily].queueFlags & needed) != needed)
    missing.push_back("queue family " + std::to_string(host.queueFamily) + " lacks graphics or compute");

  const EnabledFeatures enabled = enabledFeatures(host.enabledFeatures);
  if (!enabled.dynamicRendering) missing.emplace_back("feature dynamicRendering is not enabled");
  if (!enabled.synchronization2) missing.emplace_back("feature synchronization2 is not enabled");
  if (!enabled.maintenance4) missing.emplace_back("feature maintenance4 is not enabled");
  if (!enabled.storageImageWriteWithoutFormat) missing.emplace_back("feature shaderStorageImageWriteWithoutFormat is not enabled");

  for (const FormatNeed& need : kFormats) {
    VkFormatProperties format;
    vk.GetPhysicalDeviceFormatProperties(host.physicalDevice, need.format, &format);
    const VkFormatFeatureFlags have = need.image ? format.optimalTilingFeatures : format.bufferFeatures;
    if ((have & need.features) != need.features)
      missing.push_back(std::string(need.name) + " lacks the " + (need.image ? "image" : "buffer") + " features for " + need.why);
  }
  return missing;
}

bool hasExtension(const vkclouds::HostDevice& host, const char* name) {
  for (const char* extension : host.enabledExtensions)
    if (extension != nullptr && std::strcmp(extension, name) == 0) return true;
  return false;
}

}  // namespace clouds::api
