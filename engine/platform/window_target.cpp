#include "engine/platform/window_target.h"

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"

namespace engine {

WindowTarget::WindowTarget(GpuContext& context, Window& window)
    : context_(context), window_(window), swapchain_(std::make_unique<Swapchain>(context, window.framebufferSize())) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore;
  VK_CHECK(vkCreateSemaphore(context.device(), &info, nullptr, &semaphore));
  imageAvailable_ = DeviceHandle<VkSemaphore>(context.device(), semaphore, vkDestroySemaphore);
}

bool WindowTarget::acquire() {
  const VkExtent2D size = window_.framebufferSize();
  if (size.width == 0 || size.height == 0) return false;  // minimised
  if (stale_ || size.width != swapchain_->extent().width || size.height != swapchain_->extent().height) {
    swapchain_->recreate(size);
    stale_ = false;
    ++recreations_;
  }
  const VkResult result =
      VK_CHECK_ALLOW(vkAcquireNextImageKHR(context_.device(), swapchain_->get(), UINT64_MAX, imageAvailable_.get(),
                                           VK_NULL_HANDLE, &imageIndex_),
                     VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) {
    stale_ = true;  // nothing was acquired; rebuild next time
    return false;
  }
  stale_ = result == VK_SUBOPTIMAL_KHR;  // still usable this frame
  return true;
}

ImageHandle WindowTarget::importOutput(RenderGraph& graph) {
  // A freshly acquired image: contents undefined, writes must wait for the
  // acquire semaphore, which the submit waits on at colour-output.
  imageState_ = ResourceState{};
  imageState_.writeStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  ImportedImage image;
  image.image = swapchain_->image(imageIndex_);
  image.view = swapchain_->view(imageIndex_);
  image.desc = ImageDesc::image2D(extent().width, extent().height, format(), swapchain_->usage());
  image.state = &imageState_;
  return graph.importImage("swapchain", image);
}

void WindowTarget::addOutputPass(RenderGraph& graph, ImageHandle output) {
  graph.addPass<NoPassData>(
      "present",
      [&](PassBuilder& b, NoPassData&) {
        b.read(output, Access::Present);
        b.sideEffect();
      },
      [](const PassResources&, const NoPassData&, VkCommandBuffer) {});
}

SubmitSync WindowTarget::submitSync() const {
  return {imageAvailable_.get(), VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          swapchain_->renderFinished(imageIndex_)};
}

void WindowTarget::finishFrame() {
  const VkSemaphore wait = swapchain_->renderFinished(imageIndex_);
  const VkSwapchainKHR swapchain = swapchain_->get();
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain;
  info.pImageIndices = &imageIndex_;
  const VkResult result =
      VK_CHECK_ALLOW(vkQueuePresentKHR(context_.queue(), &info), VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR);
  if (result != VK_SUCCESS) stale_ = true;
}

}  // namespace engine
