#include "samples/cloud_bench/gpu_timing.h"

#include <algorithm>
#include <chrono>

#include "engine/gpu/barriers.h"

namespace bench {
namespace {

Timing summarise(std::vector<double> samples) {
  Timing timing;
  if (samples.empty()) return timing;
  std::sort(samples.begin(), samples.end());
  timing.medianMs = samples[samples.size() / 2];
  timing.minMs = samples.front();
  timing.samples = static_cast<int>(samples.size());
  return timing;
}

}  // namespace

Timing timeGpu(engine::FrameRecorder& recorder, int warmup, int iterations,
               const std::function<void(VkCommandBuffer, int)>& record) {
  VkCommandBuffer cmd = recorder.begin();
  for (int i = 0; i < warmup + iterations; ++i) {
    const uint32_t scope = i >= warmup ? recorder.timer().begin(cmd, "run") : UINT32_MAX;
    record(cmd, i);
    recorder.timer().end(cmd, scope);
    engine::computeToComputeBarrier(cmd);
  }
  recorder.submit();
  recorder.finish();
  std::vector<double> samples;
  for (const engine::ScopeTime& t : recorder.lastTimings()) samples.push_back(t.milliseconds);
  return summarise(samples);
}

Timing timeCpu(int warmup, int iterations, const std::function<void(int)>& work) {
  std::vector<double> samples;
  for (int i = 0; i < warmup + iterations; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work(i);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (i >= warmup) samples.push_back(ms);
  }
  return summarise(samples);
}

}  // namespace bench
