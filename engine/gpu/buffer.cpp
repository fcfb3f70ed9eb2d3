#include "engine/gpu/buffer.h"

#include <stdexcept>
#include <utility>

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"

namespace engine {

Buffer::Buffer(GpuContext& context, const BufferDesc& desc, std::string name)
    : context_(&context), desc_(desc), name_(std::move(name)) {
  if (desc.size == 0) throw std::runtime_error("buffer '" + name_ + "' has size 0");
  const VkDeviceSize storageLimit = context.limits().maxStorageBufferRange;
  if ((desc.usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) && desc.size > storageLimit)
    throw std::runtime_error("storage buffer '" + name_ + "' needs " + std::to_string(desc.size >> 20) +
                             " MiB but the device's maxStorageBufferRange is " + std::to_string(storageLimit >> 20) +
                             " MiB");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = desc.size;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (const VkResult result = context.vk().CreateBuffer(context.device(), &info, context.allocator(), &buffer_); result != VK_SUCCESS)
    throw std::runtime_error("cannot create buffer '" + name_ + "' of " + std::to_string(desc.size >> 20) +
                             " MiB: vkCreateBuffer returned " + vkResultName(result));
  VkMemoryRequirements requirements;
  context.vk().GetBufferMemoryRequirements(context.device(), buffer_, &requirements);
  try {
    allocation_ = context.memory().allocate(requirements, desc.memory, name_);
    VK_CHECK(context.vk().BindBufferMemory(context.device(), buffer_, allocation_.memory, 0));
  } catch (...) {
    destroy();
    throw;
  }
  context.setDebugName(buffer_, VK_OBJECT_TYPE_BUFFER, name_);
}

Buffer::~Buffer() { destroy(); }

Buffer::Buffer(Buffer&& other) noexcept
    : context_(other.context_),
      desc_(other.desc_),
      name_(std::move(other.name_)),
      buffer_(std::exchange(other.buffer_, VK_NULL_HANDLE)),
      allocation_(std::exchange(other.allocation_, Allocation{})) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    destroy();
    context_ = other.context_;
    desc_ = other.desc_;
    name_ = std::move(other.name_);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    allocation_ = std::exchange(other.allocation_, Allocation{});
  }
  return *this;
}

void Buffer::destroy() noexcept {
  if (!context_) return;
  if (buffer_ != VK_NULL_HANDLE) context_->vk().DestroyBuffer(context_->device(), buffer_, context_->allocator());
  context_->memory().release(allocation_);
  buffer_ = VK_NULL_HANDLE;
}

}  // namespace engine
