#include "tools/cloud_bench/gpu_timing.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

#include <sys/resource.h>

#include "engine/gpu/barriers.h"

namespace bench {
namespace {

double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto ms = [](const timeval& t) { return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) * 1e-3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

}  // namespace

Timing summarise(std::vector<double> samples) {
  Timing timing;
  if (samples.empty()) return timing;
  std::sort(samples.begin(), samples.end());
  const std::size_t middle = samples.size() / 2;
  timing.medianMs = samples.size() % 2 != 0 ? samples[middle] : 0.5 * (samples[middle - 1] + samples[middle]);
  timing.minMs = samples.front();
  timing.samples = static_cast<int>(samples.size());
  return timing;
}

double medianRatio(const std::vector<double>& numerators, const std::vector<double>& denominators) {
  if (numerators.size() != denominators.size())
    throw std::logic_error("medianRatio: " + std::to_string(numerators.size()) + " numerators for " +
                           std::to_string(denominators.size()) + " denominators");
  if (numerators.empty()) return std::numeric_limits<double>::quiet_NaN();  // a device without timestamps
  std::vector<double> ratios;
  for (std::size_t i = 0; i < numerators.size(); ++i) ratios.push_back(numerators[i] / denominators[i]);
  return summarise(ratios).medianMs;
}

namespace {
// Everything before, then everything after: the kernels are compute dispatches
// and transfers, each run after the last one's writes.
void afterEverything(const engine::VulkanFunctions& vk, VkCommandBuffer cmd) {
  engine::memoryBarrier(vk, cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}
}  // namespace

RecordFunction repeated(const engine::VulkanFunctions& vk, RecordFunction record, int times) {
  return [&vk, record = std::move(record), times](VkCommandBuffer cmd, int i) {
    for (int k = 0; k < times; ++k) {
      if (k > 0) afterEverything(vk, cmd);
      record(cmd, i * times + k);
    }
  };
}

std::vector<double> perRun(std::vector<double> samples, int times) {
  for (double& sample : samples) sample /= times;
  return samples;
}

std::vector<std::vector<double>> timeGpuRounds(engine::FrameRecorder& recorder, int warmup, int rounds,
                                               const std::vector<RecordFunction>& kernels) {
  VkCommandBuffer cmd = recorder.begin();
  const std::size_t count = kernels.size();
  // Odd rounds run the kernels in reverse order, so none always finds the caches as another leaves them.
  auto kernelAt = [count](int round, std::size_t position) { return round % 2 == 0 ? position : count - 1 - position; };
  for (int i = 0; i < warmup + rounds; ++i)
    for (std::size_t position = 0; position < count; ++position) {
      const uint32_t scope = i >= warmup ? recorder.timer().begin(cmd, "run") : UINT32_MAX;
      kernels[kernelAt(i, position)](cmd, i);
      recorder.timer().end(cmd, scope);
      afterEverything(recorder.context().vk(), cmd);
    }
  recorder.submit();
  recorder.finish();
  std::vector<std::vector<double>> samples(count);
  const std::vector<engine::ScopeTime>& times = recorder.lastTimings();
  for (std::size_t t = 0; t < times.size(); ++t)
    samples[kernelAt(warmup + static_cast<int>(t / count), t % count)].push_back(times[t].milliseconds);
  return samples;
}

Timing timeGpu(engine::FrameRecorder& recorder, int warmup, int iterations, const RecordFunction& record) {
  // The warm-up runs alone first: on lavapipe it includes compiling the shader.
  if (warmup > 0) timeGpuRounds(recorder, warmup, 0, {record});
  const double cpuStart = processCpuMs();
  auto after = [&](VkCommandBuffer cmd, int i) { record(cmd, warmup + i); };
  Timing timing = summarise(timeGpuRounds(recorder, 0, iterations, {after})[0]);
  if (iterations > 0) timing.cpuMs = (processCpuMs() - cpuStart) / iterations;
  return timing;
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
