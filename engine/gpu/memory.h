#pragma once
// Device memory: one dedicated allocation per buffer or image. vkclouds owns
// a few dozen long-lived resources, so a sub-allocator would buy nothing;
// what matters is failing clearly when a heap is full (lavapipe: one 2 GiB heap).
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/gpu/vulkan_functions.h"

namespace engine {

enum class MemoryUsage {
  DeviceLocal,    // GPU only; filled by transfers
  HostUpload,     // CPU writes, GPU reads (mapped)
  HostReadback,   // GPU writes, CPU reads (mapped, cached when possible)
};

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  uint32_t heap = 0;
  void* mapped = nullptr;  // set for host usages
};

// An allocation that the device (or one of its limits) cannot hold.
class OutOfDeviceMemoryError : public std::runtime_error {
 public:
  explicit OutOfDeviceMemoryError(const std::string& message) : std::runtime_error(message) {}
};

// A size for messages, in whole MiB rounded up ("769 MiB").
std::string mebibytes(VkDeviceSize bytes);
// Two sizes a message compares ("needs A; the device has B left"): both in whole MiB rounded up, or both in bytes
// where whole MiB would read the same ("needs 2048 MiB; has 2048 MiB left" told nothing).
struct SizesApart {
  std::string first, second;
};
SizesApart mebibytesApart(VkDeviceSize first, VkDeviceSize second);

class MemoryAllocator {
 public:
  // `allocator`: a host engine's callbacks for vkAllocateMemory, or null.
  MemoryAllocator(const VulkanFunctions& vk, VkPhysicalDevice physical, VkDevice device,
                  const VkAllocationCallbacks* allocator = nullptr);

  // Throws std::runtime_error naming `what`, the size and the heap when it cannot.
  Allocation allocate(const VkMemoryRequirements& requirements, MemoryUsage usage, std::string_view what);
  void release(Allocation& allocation) noexcept;

  VkDeviceSize heapSize(uint32_t heap) const { return properties_.memoryHeaps[heap].size; }
  // What this allocator holds now, over every heap.
  VkDeviceSize usedBytes() const;
  // The most that one device-local heap has left (what this allocator has not
  // taken of it): for checks of a whole object before its first allocation.
  VkDeviceSize deviceLocalBytesLeft() const;
  uint32_t allocationCount() const { return allocations_; }

 private:
  uint32_t chooseType(uint32_t typeBits, MemoryUsage usage, std::string_view what) const;

  const VulkanFunctions& vk_;
  VkDevice device_;
  const VkAllocationCallbacks* allocator_;
  VkPhysicalDeviceMemoryProperties properties_{};
  VkDeviceSize maxAllocationSize_ = 0;
  std::vector<VkDeviceSize> used_;
  uint32_t allocations_ = 0;
};

}  // namespace engine
