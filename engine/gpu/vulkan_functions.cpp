#include "engine/gpu/vulkan_functions.h"

#include "engine/gpu/device.h"

#include <stdexcept>
#include <string>

namespace engine {
namespace {

template <typename Function>
void load(Function& function, PFN_vkVoidFunction address, const char* name) {
  if (address == nullptr) throw std::runtime_error(std::string("the Vulkan implementation does not return ") + name);
  function = reinterpret_cast<Function>(address);
}

}  // namespace

VulkanFunctions VulkanFunctions::forInstance(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance) {
  if (getInstanceProcAddr == nullptr) throw std::invalid_argument("vkGetInstanceProcAddr is null");
  VulkanFunctions vk;
#define ENGINE_VK_LOAD(name) load(vk.name, getInstanceProcAddr(instance, "vk" #name), "vk" #name);
  ENGINE_VK_INSTANCE_COMMANDS(ENGINE_VK_LOAD)
#undef ENGINE_VK_LOAD
  return vk;
}

VulkanFunctions VulkanFunctions::forDevice(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance,
                                           VkDevice device) {
  VulkanFunctions vk = forInstance(getInstanceProcAddr, instance);
#define ENGINE_VK_LOAD(name) load(vk.name, vk.GetDeviceProcAddr(device, "vk" #name), "vk" #name);
  ENGINE_VK_DEVICE_COMMANDS(ENGINE_VK_LOAD)
#undef ENGINE_VK_LOAD
  return vk;
}

DeviceFunctions loadDeviceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance, VkDevice device,
                                    bool pushDescriptors, bool debugUtils) {
  auto getDeviceProcAddr =
      reinterpret_cast<PFN_vkGetDeviceProcAddr>(getInstanceProcAddr(instance, "vkGetDeviceProcAddr"));
  DeviceFunctions functions;
  if (pushDescriptors)
    functions.cmdPushDescriptorSet =
        reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(getDeviceProcAddr(device, "vkCmdPushDescriptorSetKHR"));
  if (debugUtils) {
    functions.setDebugUtilsObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        getInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
    functions.cmdBeginDebugUtilsLabel = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
        getInstanceProcAddr(instance, "vkCmdBeginDebugUtilsLabelEXT"));
    functions.cmdEndDebugUtilsLabel = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
        getInstanceProcAddr(instance, "vkCmdEndDebugUtilsLabelEXT"));
  }
  return functions;
}

}  // namespace engine
