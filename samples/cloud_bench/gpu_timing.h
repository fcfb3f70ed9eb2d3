#pragma once
// Timing GPU work with timestamps: a kernel recorded many times in one
// command buffer, separated by barriers, after a warm-up (first dispatches
// compile the shader on lavapipe), reported as the median.
#include <functional>
#include <vector>

#include "engine/gpu/context.h"
#include "engine/platform/frame_recorder.h"

namespace bench {

struct Timing {
  double medianMs = 0.0;
  double minMs = 0.0;
  int samples = 0;
};

Timing timeGpu(engine::FrameRecorder& recorder, int warmup, int iterations,
               const std::function<void(VkCommandBuffer, int)>& record);
// Wall-clock timing of CPU work (median of `iterations` after `warmup`).
Timing timeCpu(int warmup, int iterations, const std::function<void(int)>& work);

// A compute-to-compute barrier over all memory: iteration i+1 sees i's writes.

}  // namespace bench
