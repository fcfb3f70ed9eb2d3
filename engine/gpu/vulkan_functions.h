#pragma once
// The Vulkan commands the engine core, its window layers and the clouds module call, loaded
// once through one vkGetInstanceProcAddr: the Vulkan loader's for a device
// the engine creates, the host's for a borrowed one, so the module runs on
// whatever loader, layers or dispatch the host uses and links no loader itself.
#include <vulkan/vulkan.h>

namespace engine {

// The commands taken from the instance (physical-device queries).
#define ENGINE_VK_INSTANCE_COMMANDS(X) \
  X(GetDeviceProcAddr)                 \
  X(GetPhysicalDeviceFeatures2)        \
  X(GetPhysicalDeviceFormatProperties) \
  X(GetPhysicalDeviceImageFormatProperties) \
  X(GetPhysicalDeviceMemoryProperties) \
  X(GetPhysicalDeviceProperties)       \
  X(GetPhysicalDeviceProperties2)      \
  X(GetPhysicalDeviceQueueFamilyProperties)

// The commands taken from the device.
#define ENGINE_VK_DEVICE_COMMANDS(X)                                                                            \
  X(AllocateCommandBuffers) X(AllocateDescriptorSets) X(AllocateMemory) X(BeginCommandBuffer) X(BindBufferMemory) \
  X(BindImageMemory) X(CmdBeginRenderPass) X(CmdBeginRendering) X(CmdBindDescriptorSets) X(CmdBindPipeline) X(CmdBlitImage)             \
  X(CmdCopyBuffer) X(CmdCopyBufferToImage) X(CmdCopyImageToBuffer) X(CmdDispatch) X(CmdDraw) X(CmdEndRenderPass) X(CmdEndRendering)   \
  X(CmdPipelineBarrier2) X(CmdPushConstants) X(CmdResetQueryPool) X(CmdSetScissor) X(CmdSetViewport)             \
  X(CmdWriteTimestamp2) X(CreateBuffer) X(CreateBufferView) X(CreateCommandPool) X(CreateComputePipelines)        \
  X(CreateDescriptorPool) X(CreateDescriptorSetLayout) X(CreateFence) X(CreateFramebuffer) X(CreateGraphicsPipelines) X(CreateImage)   \
  X(CreateImageView) X(CreatePipelineLayout) X(CreateQueryPool) X(CreateRenderPass) X(CreateSampler) X(CreateShaderModule)            \
  X(DestroyBuffer) X(DestroyBufferView) X(DestroyCommandPool) X(DestroyDescriptorPool)                            \
  X(DestroyDescriptorSetLayout) X(DestroyFence) X(DestroyFramebuffer) X(DestroyImage) X(DestroyImageView) X(DestroyPipeline)            \
  X(DestroyPipelineLayout) X(DestroyQueryPool) X(DestroyRenderPass) X(DestroySampler) X(DestroyShaderModule) X(DeviceWaitIdle)         \
  X(EndCommandBuffer) X(FreeCommandBuffers) X(FreeMemory) X(GetBufferMemoryRequirements)                         \
  X(GetImageMemoryRequirements) X(GetQueryPoolResults) X(MapMemory) X(QueueSubmit2) X(QueueWaitIdle)              \
  X(ResetDescriptorPool) X(ResetFences) X(UpdateDescriptorSets) X(WaitForFences)

struct VulkanFunctions {
#define ENGINE_VK_MEMBER(name) PFN_vk##name name = nullptr;
  ENGINE_VK_INSTANCE_COMMANDS(ENGINE_VK_MEMBER)
  ENGINE_VK_DEVICE_COMMANDS(ENGINE_VK_MEMBER)
#undef ENGINE_VK_MEMBER

  // The instance's commands; throws std::runtime_error naming one `getInstanceProcAddr` does not return.
  static VulkanFunctions forInstance(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance);
  // The same and the device's commands.
  static VulkanFunctions forDevice(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance, VkDevice device);
};

}  // namespace engine
