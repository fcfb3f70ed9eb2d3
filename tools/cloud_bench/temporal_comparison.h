#pragma once
// The full frame with temporal reprojection off, at 1/4 and at 1/16 of the
// cloud pixels a frame, side by side in one run (cloud_bench --frame).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cloud_bench/frame_bench.h"

namespace bench {

// `preset`: the frames already measured with the preset's own setting, one per size (reused, not measured again).
nlohmann::json temporalComparison(engine::GpuContext& context, const std::vector<uint32_t>& sizes,
                                  const FrameBenchOptions& options, const std::vector<FrameBenchResult>& preset);

}  // namespace bench
