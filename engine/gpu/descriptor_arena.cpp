#include "engine/gpu/descriptor_arena.h"

#include "engine/gpu/vk_check.h"

namespace engine {

DescriptorArena::~DescriptorArena() {
  for (auto& [index, slot] : slots_)
    for (VkDescriptorPool pool : slot.pools) vk_.DestroyDescriptorPool(device_, pool, allocator_);
}

VkDescriptorPool DescriptorArena::createPool() const {
  // Room for a frame of the clouds' passes (a handful of bindings each); a full pool chains another.
  const VkDescriptorPoolSize sizes[] = {
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 256},        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1024},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1024}, {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 256},
      {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 256},          {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1024},
      {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, 256},
  };
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = 256;
  info.poolSizeCount = static_cast<uint32_t>(std::size(sizes));
  info.pPoolSizes = sizes;
  VkDescriptorPool pool;
  VK_CHECK(vk_.CreateDescriptorPool(device_, &info, allocator_, &pool));
  return pool;
}

void DescriptorArena::reset(uint32_t index) {
  Slot& slot = slots_[index];
  for (VkDescriptorPool pool : slot.pools) VK_CHECK(vk_.ResetDescriptorPool(device_, pool, 0));
  slot.inUse = 0;
}

VkDescriptorSet DescriptorArena::allocate(VkDescriptorSetLayout layout) {
  Slot& slot = slots_[current_];
  for (;;) {
    if (slot.inUse == slot.pools.size()) slot.pools.push_back(createPool());
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = slot.pools[slot.inUse];
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set;
    const VkResult result = VK_CHECK_ALLOW(vk_.AllocateDescriptorSets(device_, &info, &set), VK_ERROR_OUT_OF_POOL_MEMORY,
                                           VK_ERROR_FRAGMENTED_POOL);
    if (result == VK_SUCCESS) return set;
    ++slot.inUse;  // this pool is full: the next one
  }
}

}  // namespace engine
