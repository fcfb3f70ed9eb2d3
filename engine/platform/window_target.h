#pragma once
// Windowed output: acquires a swapchain image, imports it into the frame's
// graph, presents it after submit. Handles resize, minimise (0x0: frames
// are skipped) and out-of-date or suboptimal swapchains (recreated).
#include <memory>

#include "engine/gpu/device_handle.h"
#include "engine/platform/render_target.h"
#include "engine/platform/swapchain.h"
#include "engine/platform/window.h"

namespace engine {

class GpuContext;

class WindowTarget final : public RenderTarget {
 public:
  WindowTarget(GpuContext& context, Window& window);

  VkExtent2D extent() const override { return swapchain_->extent(); }
  VkFormat format() const override { return swapchain_->format(); }
  bool acquire() override;
  ImageHandle importOutput(RenderGraph& graph) override;
  void addOutputPass(RenderGraph& graph, ImageHandle output) override;
  SubmitSync submitSync() const override;
  void finishFrame() override;

  uint32_t recreations() const { return recreations_; }

 private:
  GpuContext& context_;
  Window& window_;
  std::unique_ptr<Swapchain> swapchain_;
  DeviceHandle<VkSemaphore> imageAvailable_;
  uint32_t imageIndex_ = 0;
  bool stale_ = false;
  uint32_t recreations_ = 0;
  ResourceState imageState_;
};

}  // namespace engine
