#include "engine/platform/frame_recorder.h"

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"

namespace engine {

FrameRecorder::FrameRecorder(GpuContext& context, uint32_t maxTimedPasses)
    : context_(context), timer_(context, maxTimedPasses) {
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = context.queueFamily();
  VkCommandPool pool;
  VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &pool));
  pool_ = DeviceHandle<VkCommandPool>(context.device(), pool, vkDestroyCommandPool);

  VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocateInfo.commandPool = pool;
  allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocateInfo.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(context.device(), &allocateInfo, &cmd_));
  context.setDebugName(cmd_, VK_OBJECT_TYPE_COMMAND_BUFFER, "frame");

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  VK_CHECK(vkCreateFence(context.device(), &fenceInfo, nullptr, &fence));
  fence_ = DeviceHandle<VkFence>(context.device(), fence, vkDestroyFence);
}

FrameRecorder::~FrameRecorder() {
  if (pending_) {
    const VkFence fence = fence_.get();
    vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX);
  }
}

void FrameRecorder::finish() {
  if (!pending_) return;
  const VkFence fence = fence_.get();
  VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(context_.device(), 1, &fence));
  pending_ = false;
  lastTimings_ = timer_.collect();
  lastTimingsFrame_ = submitted_ - 1;
  stats_.add(lastTimings_);
}

VkCommandBuffer FrameRecorder::begin() {
  finish();
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &info));
  timer_.reset(cmd_);
  return cmd_;
}

void FrameRecorder::submit(const SubmitSync& sync) {
  VK_CHECK(vkEndCommandBuffer(cmd_));
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd_;
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = sync.wait;
  wait.stageMask = sync.waitStages;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = sync.signal;
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = sync.wait ? 1 : 0;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  submit.signalSemaphoreInfoCount = sync.signal ? 1 : 0;
  submit.pSignalSemaphoreInfos = &signal;
  VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submit, fence_.get()));
  pending_ = true;
  ++submitted_;
}

}  // namespace engine
