#pragma once
// Large scenes: the whole sky-scene frame with N clouds at equal covered
// pixels (the single default cloud's box split into an s x s wall of boxes,
// N = s^2, each with 1/N of its cells), and a scene file's sky (the Fig. 9
// field). 60 Hz frames, each cloud at its own steps per second; per frame the
// GPU time, the clouds' share, the module's passes by kind, the work the
// scheduler ran and the memory held.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/gpu/context.h"
#include "samples/sky_scene/sky_renderer.h"

namespace bench {

struct FieldBenchOptions {
  uint32_t width = 640, height = 360;
  std::string quality = "medium";
  // A wall of 1024 tiny clouds fills the atlas of their copies in 32 frames (TinyCloudAtlas::kBakesPerFrame a frame),
  // drawing the clouds not yet copied one by one meanwhile: the warm-up is the scene's start, measured apart.
  int warmup = 40, frames = 120;
  std::vector<uint32_t> counts = {1, 16, 64, 256, 1024};  // perfect squares
  std::filesystem::path scene;  // a scene file measured after the walls; empty: none
  uint32_t simulations = 32;    // the largest count again over this many simulations (instances); 0: not
  uint32_t repeats = 1;         // each scene run this many times in turn, each frame timed as its least (leastOf)
};

struct FieldRun {
  std::string name;
  uint32_t clouds = 0;
  uint32_t grid = 0;  // cells along a cloud's longest side (the largest, for a scene file)
  double frameMs = 0.0, minMs = 0.0, maxMs = 0.0;  // median, fastest and slowest frame (summed GPU passes)
  double p95Ms = 0.0;  // the 95th percentile frame: a spike that recurs shows there, a burst of machine load not
  double cloudsWorstMs = 0.0;  // the slowest frame the clouds make (cloudsWorstMs)
  double cloudsMs = 0.0;                           // median of the clouds pass (all the module's work)
  double passesPerFrame = 0.0;                     // the module's passes, mean
  double stepsPerFrame = 0.0, lightsPerFrame = 0.0, deferredPerFrame = 0.0, culledPerFrame = 0.0, tinyPerFrame = 0.0;
  double stepRate = 0.0;  // CA steps run against the steps the clouds' rates ask for (1: none deferred)
  std::map<std::string, double> kindMs;            // the module's pass kinds, mean ms a frame
  uint64_t deviceBytes = 0;                        // the module's device memory at the end
  // Every frame's, the warm-up's first: where a spike falls, and what the module did that frame.
  std::vector<double> frameSeriesMs, cloudsSeriesMs;
  std::vector<uint32_t> tinySeries, lightsSeries;
};

// The sky scene's default camera looking at N clouds (N a perfect square) with
// the default cloud's total box and cells; with `simulations` > 0 cloud i
// shows simulation i % simulations (instances of the first clouds).
sky_scene::SceneSettings equalCoverageScene(uint32_t count, const vkclouds::Quality& quality, uint32_t simulations);

struct NamedScene {
  std::string name;
  sky_scene::SceneSettings scene;
};
// The medians, range, percentile and the clouds' worst frame of `run`'s series after `warmup` frames.
void summarizeFrames(FieldRun& run, int warmup);

// The scenes measured in turn, frame by frame (each its own renderer): the machine's speed drifts over minutes, so
// ratios between the scenes come from the same moments.
std::vector<FieldRun> benchmarkScenesInTurn(engine::GpuContext& context, const std::vector<NamedScene>& scenes,
                                            const FieldBenchOptions& options);

// Every run of `options`, printed as a table (ratios against the first run) and returned.
std::vector<FieldRun> benchmarkFields(engine::GpuContext& context, const FieldBenchOptions& options);
nlohmann::json fieldJson(const std::vector<FieldRun>& runs);

}  // namespace bench
