#pragma once
// Timing GPU work with timestamps: a kernel recorded many times in one
// command buffer, separated by barriers, after a warm-up (first dispatches
// compile the shader on lavapipe), reported as the median.
#include <functional>
#include <vector>

#include "engine/gpu/context.h"
#include "engine/gpu/vulkan_functions.h"
#include "engine/platform/frame_recorder.h"

namespace bench {

struct Timing {
  double medianMs = 0.0;
  double minMs = 0.0;
  int samples = 0;
  // timeGpu only: this process's CPU time per run, all threads (on a CPU
  // driver such as lavapipe, the device's work; unlike timestamps, time the
  // machine gives to other guests does not count).
  double cpuMs = 0.0;
};

using RecordFunction = std::function<void(VkCommandBuffer, int)>;

Timing timeGpu(engine::FrameRecorder& recorder, int warmup, int iterations, const RecordFunction& record);

// Several kernels timed in rounds, one of each per round (in the order given,
// reversed in odd rounds), so a shared machine that slows down for a while slows all of them alike:
// per-kernel samples, whose per-round ratios (medianRatio) compare like with
// like. The recorder needs a timer scope per kernel and round.
std::vector<std::vector<double>> timeGpuRounds(engine::FrameRecorder& recorder, int warmup, int rounds,
                                               const std::vector<RecordFunction>& kernels);
// `record` run `times` times in a row (runs i * times ... i * times + times - 1),
// each after the last one's writes: in timeGpuRounds one timed scope then covers
// a window `times` runs long, less exposed to a burst of load on a shared
// machine than a single short run. perRun() turns its samples into per-run times.
RecordFunction repeated(const engine::VulkanFunctions& vk, RecordFunction record, int times);
std::vector<double> perRun(std::vector<double> samples, int times);
Timing summarise(std::vector<double> samples);
// The median over i of numerators[i] / denominators[i] (NaN for none).
double medianRatio(const std::vector<double>& numerators, const std::vector<double>& denominators);
// Wall-clock timing of CPU work (median of `iterations` after `warmup`).
Timing timeCpu(int warmup, int iterations, const std::function<void(int)>& work);

}  // namespace bench
