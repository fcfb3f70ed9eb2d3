#pragma once
// The full frame at several settings of one quality knob, side by side in one
// run (cloud_bench --frame): temporal reprojection off, at 1/4 and at 1/16 of
// the cloud pixels a frame; light updates whole, spread as the update budget
// needs, or over 3 or 6 frames; the baseline; the scattering model.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cloud_bench/frame_bench.h"

namespace bench {

struct FrameKnob {
  std::string title, column, key;  // the table's title, the column's name, the JSON's
  std::vector<unsigned> values;
  std::function<void(FrameSetting&, unsigned)> set;
  std::function<std::string(unsigned)> label;
};
FrameKnob temporalKnob();
FrameKnob lightFramesKnob();
// The frame as it was before its speed work (0: every cloud pixel marched a frame, the light swept one slice a
// dispatch and whole in one frame, at the light scale's share of any grid; the same clouds, model and shadows)
// against the preset (1).
FrameKnob baselineKnob();
// The light's resolution by the optical depth of its cells (CloudQuality::lightCellDepth): off (0), the preset's (1).
FrameKnob lightCellDepthKnob();
// The default cloud's scattering model: the escape model alone (0) and the orders model (1, the default), at the
// preset: what the orders cost a frame.
FrameKnob modelKnob();

// Per size the knob's values measured in turn, frame by frame (benchmarkFramesInTurn); the clouds' ratio is against
// the knob's first value.
nlohmann::json compareFrames(engine::GpuContext& context, const std::vector<uint32_t>& sizes, const FrameBenchOptions& options,
                             const FrameKnob& knob);

// The frame-cost targets as rows, from compareFrames' JSON of the temporal, the light-frames and the baseline
// knobs: per grid, the clouds' share at temporal 1/4 against off (at most 0.35x), the worst frame over the median
// with the preset's light updates (at most 1.5x), and at 64^3 and 256^3 the preset's frame over the baseline's (at
// most 1/2 and 1/3). Returns them as JSON too.
nlohmann::json printFrameTargets(const nlohmann::json& temporal, const nlohmann::json& lightFrames, const nlohmann::json& baseline,
                                 unsigned presetLightFrames);

}  // namespace bench
