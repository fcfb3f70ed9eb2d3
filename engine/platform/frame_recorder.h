#pragma once
// One frame in flight: a command buffer, its fence and GPU timer. begin()
// waits for the previous frame, so resources written by the host between
// frames (uniforms) and the graph's pooled transients are never in use.
#include <vulkan/vulkan.h>

#include <vector>

#include "engine/gpu/device_handle.h"
#include "engine/gpu/gpu_timer.h"

namespace engine {

class GpuContext;

struct SubmitSync {
  VkSemaphore wait = VK_NULL_HANDLE;
  VkPipelineStageFlags2 waitStages = 0;
  VkSemaphore signal = VK_NULL_HANDLE;
};

class FrameRecorder {
 public:
  explicit FrameRecorder(GpuContext& context, uint32_t maxTimedPasses = 64);
  ~FrameRecorder();

  // Waits for the previous frame, collects its timings, begins recording.
  VkCommandBuffer begin();
  void submit(const SubmitSync& sync = {});
  // Waits for the last submitted frame and collects its timings.
  void finish();

  GpuTimer& timer() { return timer_; }
  const GpuContext& context() const { return context_; }
  const std::vector<ScopeTime>& lastTimings() const { return lastTimings_; }
  // Which frame lastTimings() is of, counting submitted frames from 0 (meaningless before the first finish).
  uint64_t lastTimingsFrame() const { return lastTimingsFrame_; }
  const TimingStats& stats() const { return stats_; }
  uint64_t framesSubmitted() const { return submitted_; }

 private:
  GpuContext& context_;
  DeviceHandle<VkCommandPool> pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  DeviceHandle<VkFence> fence_;
  GpuTimer timer_;
  bool pending_ = false;
  uint64_t submitted_ = 0;
  std::vector<ScopeTime> lastTimings_;
  uint64_t lastTimingsFrame_ = 0;
  TimingStats stats_;
};

}  // namespace engine
