#include "engine/gpu/memory.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/gpu/vk_check.h"

namespace engine {

std::string mebibytes(VkDeviceSize bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

SizesApart mebibytesApart(VkDeviceSize first, VkDeviceSize second) {
  if (first != second && mebibytes(first) == mebibytes(second))
    return {std::to_string(first) + " bytes", std::to_string(second) + " bytes"};
  return {mebibytes(first), mebibytes(second)};
}

namespace {

struct TypePreference {
  VkMemoryPropertyFlags required;
  VkMemoryPropertyFlags preferred;
};

TypePreference preferenceFor(MemoryUsage usage) {
  switch (usage) {
    case MemoryUsage::DeviceLocal:
      return {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0};
    case MemoryUsage::HostUpload:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, 0};
    case MemoryUsage::HostReadback:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
  }
  return {0, 0};
}

}  // namespace

MemoryAllocator::MemoryAllocator(const VulkanFunctions& vk, VkPhysicalDevice physical, VkDevice device,
                                 const VkAllocationCallbacks* allocator)
    : vk_(vk), device_(device), allocator_(allocator) {
  vk_.GetPhysicalDeviceMemoryProperties(physical, &properties_);
  used_.assign(properties_.memoryHeapCount, 0);
  VkPhysicalDeviceMaintenance3Properties maintenance3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &maintenance3};
  vk_.GetPhysicalDeviceProperties2(physical, &properties);
  maxAllocationSize_ = maintenance3.maxMemoryAllocationSize;
}

uint32_t MemoryAllocator::chooseType(uint32_t typeBits, MemoryUsage usage, std::string_view what) const {
  const TypePreference preference = preferenceFor(usage);
  uint32_t fallback = UINT32_MAX;
  for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = properties_.memoryTypes[i].propertyFlags;
    if ((flags & preference.required) != preference.required) continue;
    if ((flags & preference.preferred) == preference.preferred) return i;
    if (fallback == UINT32_MAX) fallback = i;
  }
  if (fallback == UINT32_MAX)
    throw std::runtime_error("no memory type fits '" + std::string(what) + "' (memory type bits " +
                             std::to_string(typeBits) + ")");
  return fallback;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& requirements, MemoryUsage usage,
                                     std::string_view what) {
  const uint32_t type = chooseType(requirements.memoryTypeBits, usage, what);
  const uint32_t heap = properties_.memoryTypes[type].heapIndex;
  if (requirements.size > maxAllocationSize_) {
    const SizesApart sizes = mebibytesApart(requirements.size, maxAllocationSize_);
    throw OutOfDeviceMemoryError("'" + std::string(what) + "' needs " + sizes.first + " in one allocation; the device allows at most " +
                                 sizes.second);
  }
  if (used_[heap] + requirements.size > heapSize(heap))
    throw OutOfDeviceMemoryError("out of GPU memory: '" + std::string(what) + "' needs " + mebibytes(requirements.size) +
                             " but heap " + std::to_string(heap) + " has " + mebibytes(used_[heap]) + " of " +
                             mebibytes(heapSize(heap)) + " in use");

  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = type;
  Allocation allocation;
  const VkResult result = vk_.AllocateMemory(device_, &info, allocator_, &allocation.memory);
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw OutOfDeviceMemoryError("out of memory allocating " + mebibytes(requirements.size) + " for '" +
                             std::string(what) + "' (" + vkResultName(result) + ")");
  VK_CHECK(result);
  allocation.size = requirements.size;
  allocation.heap = heap;
  if (usage != MemoryUsage::DeviceLocal) VK_CHECK(vk_.MapMemory(device_, allocation.memory, 0, VK_WHOLE_SIZE, 0, &allocation.mapped));
  used_[heap] += requirements.size;
  ++allocations_;
  return allocation;
}

void MemoryAllocator::release(Allocation& allocation) noexcept {
  if (allocation.memory == VK_NULL_HANDLE) return;
  vk_.FreeMemory(device_, allocation.memory, allocator_);  // also unmaps
  used_[allocation.heap] -= allocation.size;
  --allocations_;
  allocation = Allocation{};
}

VkDeviceSize MemoryAllocator::usedBytes() const {
  VkDeviceSize total = 0;
  for (VkDeviceSize bytes : used_) total += bytes;
  return total;
}

VkDeviceSize MemoryAllocator::deviceLocalBytesLeft() const {
  VkDeviceSize left = 0;
  for (uint32_t heap = 0; heap < properties_.memoryHeapCount; ++heap)
    if (properties_.memoryHeaps[heap].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      left = std::max(left, heapSize(heap) - std::min(heapSize(heap), used_[heap]));
  return left;
}

}  // namespace engine
