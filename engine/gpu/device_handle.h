#pragma once
// Move-only owner of a Vulkan object that a VkDevice destroys.
#include <vulkan/vulkan.h>

#include <utility>

namespace engine {

template <typename Handle>
class DeviceHandle {
 public:
  using Destroy = void (*)(VkDevice, Handle, const VkAllocationCallbacks*);

  DeviceHandle() = default;
  // `allocator`: the callbacks the handle was created with (a host engine's), or null.
  DeviceHandle(VkDevice device, Handle handle, Destroy destroy, const VkAllocationCallbacks* allocator = nullptr) noexcept
      : device_(device), handle_(handle), destroy_(destroy), allocator_(allocator) {}
  DeviceHandle(DeviceHandle&& other) noexcept
      : device_(other.device_),
        handle_(std::exchange(other.handle_, VK_NULL_HANDLE)),
        destroy_(other.destroy_),
        allocator_(other.allocator_) {}
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
      destroy_ = other.destroy_;
      allocator_ = other.allocator_;
    }
    return *this;
  }
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  ~DeviceHandle() { reset(); }

  Handle get() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ != VK_NULL_HANDLE; }

  void reset() noexcept {
    if (handle_ != VK_NULL_HANDLE) destroy_(device_, handle_, allocator_);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
  const VkAllocationCallbacks* allocator_ = nullptr;
};

}  // namespace engine
