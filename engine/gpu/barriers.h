#pragma once
// Single synchronization2 barriers for code that records outside the render
// graph's passes (transfers, dispatch sequences inside one pass, benchmarks).
// Between passes, the graph places barriers itself.
#include <vulkan/vulkan.h>

#include "engine/gpu/vulkan_functions.h"

namespace engine {

class Image;

// A global memory dependency.
void memoryBarrier(const VulkanFunctions& vk, VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// Compute storage writes before the next dispatch's storage reads, texel-view
// reads and writes.
void computeToComputeBarrier(const VulkanFunctions& vk, VkCommandBuffer cmd);

// A layout transition of `levels` mip levels from `baseLevel`, layer 0.
void imageBarrier(const VulkanFunctions& vk, VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, uint32_t baseLevel = 0, uint32_t levels = VK_REMAINING_MIP_LEVELS);

}  // namespace engine
