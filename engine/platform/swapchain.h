#pragma once
// The swapchain and what each of its images needs: a view, the state the
// render graph tracks, and a semaphore signalled when its frame is done.
#include <vulkan/vulkan.h>

#include <vector>

#include "engine/gpu/device_handle.h"
#include "engine/graph/resources.h"

namespace engine {

class GpuContext;

class Swapchain {
 public:
  Swapchain(GpuContext& context, VkExtent2D wanted);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Rebuilds for a new window size (waits for the device to go idle).
  void recreate(VkExtent2D wanted);

  VkSwapchainKHR get() const { return swapchain_; }
  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  VkImageUsageFlags usage() const { return usage_; }
  VkImage image(uint32_t index) const { return images_[index]; }
  VkImageView view(uint32_t index) const { return views_[index].get(); }
  VkSemaphore renderFinished(uint32_t index) const { return renderFinished_[index].get(); }

 private:
  void create(VkExtent2D wanted, VkSwapchainKHR old);
  void releaseImages();

  GpuContext& context_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage_ = 0;
  std::vector<VkImage> images_;
  std::vector<DeviceHandle<VkImageView>> views_;
  std::vector<DeviceHandle<VkSemaphore>> renderFinished_;
};

}  // namespace engine
