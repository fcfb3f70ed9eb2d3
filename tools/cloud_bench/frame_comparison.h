#pragma once
// The full frame at several settings of one quality knob, side by side in one
// run (cloud_bench --frame): temporal reprojection off, at 1/4 and at 1/16 of
// the cloud pixels a frame; light updates whole, spread as the update budget
// needs, or over 3 or 6 frames.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cloud_bench/frame_bench.h"

namespace bench {

struct FrameKnob {
  std::string title, name;  // the table's title; the column's and the JSON's name
  std::vector<unsigned> values;
  std::function<void(clouds::CloudQuality&, unsigned)> set;
  std::function<unsigned(const clouds::CloudQuality&)> presetValue;  // the run measured already has this one
  std::function<std::string(unsigned)> label;
};
FrameKnob temporalKnob();
FrameKnob lightFramesKnob();

// `preset`: the frames already measured with the preset, one per size (reused, not measured again); the clouds'
// ratio is against the knob's first value.
nlohmann::json compareFrames(engine::GpuContext& context, const std::vector<uint32_t>& sizes, const FrameBenchOptions& options,
                             const std::vector<FrameBenchResult>& preset, const FrameKnob& knob);

}  // namespace bench
