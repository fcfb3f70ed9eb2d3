#pragma once
// What the frame benches make of their frames' GPU times: medians, and the
// slowest frame the clouds make apart from the host's passes.
#include <vector>

namespace bench {

// A frame's GPU milliseconds: all of its timer scopes, and the clouds' (sky_scene::isCloudsScope).
struct FrameTime {
  double all = 0.0, clouds = 0.0;
};

// The median of `values` (the upper one of an even count; 0 for none).
double median(std::vector<double> values);

// The slowest frame the clouds make: each frame's clouds' work on the median of the rest of the frames. The
// host's passes (terrain, tonemap) spike with this shared machine's load, not with the clouds' schedule; this
// leaves the spikes a frame's steps and light updates add.
double cloudsWorstMs(const std::vector<FrameTime>& frames);

}  // namespace bench
