#include "engine/gpu/sampler.h"

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"

namespace engine {

DeviceHandle<VkSampler> createSampler(GpuContext& context, const SamplerDesc& desc, std::string_view name) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = desc.filter;
  info.mipmapMode = desc.mipmapMode;
  info.addressModeU = info.addressModeV = info.addressModeW = desc.addressMode;
  info.maxLod = desc.maxLod;
  info.borderColor = desc.borderColor;
  VkSampler sampler;
  VK_CHECK(context.vk().CreateSampler(context.device(), &info, context.allocator(), &sampler));
  context.setDebugName(sampler, VK_OBJECT_TYPE_SAMPLER, name);
  return {context.device(), sampler, context.vk().DestroySampler, context.allocator()};
}

}  // namespace engine
