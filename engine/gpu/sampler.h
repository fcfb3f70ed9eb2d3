#pragma once
#include <vulkan/vulkan.h>

#include <string_view>

#include "engine/gpu/device_handle.h"

namespace engine {

class GpuContext;

struct SamplerDesc {
  VkFilter filter = VK_FILTER_LINEAR;
  VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  VkSamplerAddressMode addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  float maxLod = VK_LOD_CLAMP_NONE;
  VkBorderColor borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;  // for CLAMP_TO_BORDER
};

DeviceHandle<VkSampler> createSampler(GpuContext& context, const SamplerDesc& desc, std::string_view name);

}  // namespace engine
