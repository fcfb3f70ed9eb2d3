#pragma once
// Descriptor sets for devices without VK_KHR_push_descriptor (a host engine
// that did not enable it): DescriptorWriter allocates each set from pools
// kept per frame slot. A slot is reset when it comes round again, once the
// caller knows its frame's commands finished, so a frame's sets live exactly
// as long as its command buffer.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <vector>

#include "engine/gpu/vulkan_functions.h"

namespace engine {

class DescriptorArena {
 public:
  // Sets for one-off submissions (GpuContext::submitAndWait), reset after each wait.
  static constexpr uint32_t kImmediateSlot = UINT32_MAX;

  DescriptorArena(const VulkanFunctions& vk, VkDevice device, const VkAllocationCallbacks* allocator)
      : vk_(vk), device_(device), allocator_(allocator) {}
  ~DescriptorArena();
  DescriptorArena(const DescriptorArena&) = delete;
  DescriptorArena& operator=(const DescriptorArena&) = delete;

  // Frees every set of `slot`; its last commands must have finished.
  void reset(uint32_t slot);
  // Where later allocations come from.
  void select(uint32_t slot) { current_ = slot; }
  uint32_t selected() const { return current_; }
  VkDescriptorSet allocate(VkDescriptorSetLayout layout);

 private:
  struct Slot {
    std::vector<VkDescriptorPool> pools;
    std::size_t inUse = 0;  // pools[inUse] is the one allocations come from
  };
  VkDescriptorPool createPool() const;

  const VulkanFunctions& vk_;
  VkDevice device_;
  const VkAllocationCallbacks* allocator_;
  std::map<uint32_t, Slot> slots_;
  uint32_t current_ = 0;
};

}  // namespace engine
