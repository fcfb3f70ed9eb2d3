#pragma once
// The full sky-scene frame (terrain, sky, CA step, density, light, ray
// march, tonemap) at a fixed size, with the CA stepping at 10 steps/s under
// two frame clocks: 0.1 s frames (a CA step, smoothing and light update in
// every frame: the worst case) and 1/60 s frames (one in six frames steps).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/context.h"
#include "engine/gpu/gpu_timer.h"
#include "modules/clouds/render/cloud_quality.h"
#include "tools/cloud_bench/frame_statistics.h"
#include "vkclouds/cloud.h"

namespace bench {

struct FrameBenchResult {
  uint32_t grid = 0;
  int frames = 0;
  std::vector<std::string> passes;           // in frame order
  std::map<std::string, double> passMs;      // median GPU ms per frame, stepping every frame
  double frameMs = 0.0;                      // median of the frames' summed pass times, stepping every frame
  double realTimeFrameMs = 0.0;              // at 60 Hz frame time (a step every sixth frame): median 6-frame mean
  // The 60 Hz frames one by one: their median, the slowest (the spike a step, smoothing and light update can make
  // when they share a frame) and the clouds' share (the module's "clouds" pass, median, against the frame's).
  double realTimeMedianMs = 0.0, realTimeWorstMs = 0.0, realTimeCloudsMs = 0.0;
  double realTimeCloudsWorstMs = 0.0;  // the slowest frame the clouds make (cloudsWorstMs)
};

struct FrameBenchOptions {
  uint32_t width = 640, height = 360;
  std::string quality = "medium";
  int warmup = 5, frames = 20;
};

// What a frame is measured with: the quality, and optics in place of the default cloud's (its scattering model).
struct FrameSetting {
  clouds::CloudQuality quality;
  std::optional<vkclouds::Optics> optics;
};

// With an explicit quality instead of the preset named in `options`.
FrameBenchResult benchmarkFrame(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options,
                                const clouds::CloudQuality& quality);
// Several settings measured in turn, frame by frame (each its own scene of the same cloud): the machine's speed
// drifts over minutes (the copy baseline by 2x in a day), so ratios between settings come from the same moments.
std::vector<FrameBenchResult> benchmarkFramesInTurn(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options,
                                                    const std::vector<FrameSetting>& settings);

FrameBenchResult benchmarkFrame(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options);

// A frame's GPU milliseconds from its timer scopes: all of them, and the clouds' (sky_scene::isCloudsScope).
FrameTime frameTime(const std::vector<engine::ScopeTime>& scopes);

}  // namespace bench
