#pragma once
// The simulation benchmark for one grid size: CA step and density on GPU and
// CPU, and the two baselines measured in the same run.
#include <string>

#include "engine/gpu/context.h"
#include "tools/cloud_bench/comparison.h"
#include "tools/cloud_bench/gpu_timing.h"

namespace bench {

struct SimBenchResult {
  uint32_t size = 0;           // cube edge
  double cloudFraction = 0.0;  // when measured
  Timing gpuStep, gpuStepRulesOnly, gpuDensity, gpuUpload, cpuStep, cpuDensity;
  // The copy reads through a texel-buffer view as the step does (on lavapipe
  // the faster way, so the ceiling); the storage copy with storage-buffer loads.
  Timing copyBaseline, storageCopyBaseline, naiveBaseline;
  double stepOverCopy = 0.0;   // median of per-round ratios (timeGpuRounds)
  double stepOverStorageCopy = 0.0;
  double naiveOverStep = 0.0;
  double bytesMoved = 0.0;     // per step, what the copy baseline moves
  bool naiveAgrees = false;    // the naive shader computes the same states
  // SimBenchOptions::compareStep / compareDensity against the built-in kernels.
  Comparison comparedStep, comparedDensity;
};

struct SimBenchOptions {
  int gpuIterations = 20;
  bool cpu = true;
  uint32_t extinctionDelay = 2;
  std::string rule = "fan2014";
  // A SPIR-V build of a ca_step.comp variant to time against the built-in
  // step (empty: none). On a shared machine this is the way to tell a 3%
  // change: both run in alternation in one command buffer.
  std::string compareStep;
  // The same for a density_smooth.comp variant (the same pairs after the rounds).
  std::string compareDensity;
};

SimBenchResult benchmarkSimulation(engine::GpuContext& context, uint32_t size, const SimBenchOptions& options);

}  // namespace bench
