#pragma once
// The density kernels as a simulation runs them, once per CA step: smoothing
// the last two states into the density pairs, and the pairs' upload into the
// sampled image, over the cloud's content box after a first whole pass.
#include <string>

#include "engine/gpu/context.h"
#include "engine/platform/frame_recorder.h"
#include "modules/clouds/sim/ca_config.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/ca_state_buffers.h"
#include "modules/clouds/sim/grid.h"
#include "modules/clouds/sim/probability_field.h"
#include "tools/cloud_bench/comparison.h"

namespace bench {

inline constexpr uint32_t kBenchDensityRadius = 1;  // the default

struct DensityBenchInputs {
  const clouds::CaConfig& config;
  const clouds::ProbabilityField& field;
  const clouds::CaState& initial;     // the start state, which the content box depends on
  const clouds::CaStatePair& states;  // two consecutive states of the developed cloud
  const clouds::BitLayout& layout;
};

struct DensityBenchResult {
  Timing smoothing, upload;
  Comparison compared;  // `compareDensity` against the built-in smoothing
};

// `compareDensity`: a SPIR-V build of a density_smooth.comp variant (empty: none).
DensityBenchResult benchmarkDensity(engine::GpuContext& context, engine::FrameRecorder& recorder, const DensityBenchInputs& in,
                                    int iterations, int comparedRounds, const std::string& compareDensity);

}  // namespace bench
