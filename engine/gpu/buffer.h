#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <string>

#include "engine/gpu/memory.h"

namespace engine {

class GpuContext;

struct BufferDesc {
  VkDeviceSize size = 0;
  VkBufferUsageFlags usage = 0;
  MemoryUsage memory = MemoryUsage::DeviceLocal;

  bool operator==(const BufferDesc&) const = default;
};

class Buffer {
 public:
  Buffer() = default;
  // Throws std::runtime_error when the size is zero or exceeds the device's
  // storage-buffer range (for storage buffers) or memory.
  Buffer(GpuContext& context, const BufferDesc& desc, std::string name);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer get() const { return buffer_; }
  VkDeviceSize size() const { return desc_.size; }
  const BufferDesc& desc() const { return desc_; }
  const std::string& name() const { return name_; }
  // Host pointer for HostUpload / HostReadback buffers, null otherwise.
  void* mapped() const { return allocation_.mapped; }
  std::span<std::byte> bytes() const { return {static_cast<std::byte*>(allocation_.mapped), mapped() ? desc_.size : 0}; }

 private:
  void destroy() noexcept;

  GpuContext* context_ = nullptr;
  BufferDesc desc_;
  std::string name_;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  Allocation allocation_;
};

}  // namespace engine
