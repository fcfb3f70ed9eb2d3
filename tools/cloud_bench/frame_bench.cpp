#include "tools/cloud_bench/frame_bench.h"

#include <algorithm>
#include <memory>
#include <numeric>
#include <optional>

#include "engine/platform/executable_path.h"
#include "modules/clouds/api/conversion.h"
#include "engine/platform/headless_target.h"
#include "engine/platform/progress_line.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_renderer.h"

namespace bench {
namespace {

// One setting's scene, renderer and samples.
class FrameRun {
 public:
  FrameRun(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options, const FrameSetting& setting)
      : context_(context), target_(context, {options.width, options.height}), recorder_(context) {
    scene_.terrain = engine::executableDirectory() / "terrain.glb";
    scene_.quality = clouds::api::toPublic(setting.quality);
    vkclouds::CloudDesc cloud = sky_scene::defaultCloud();
    if (setting.optics) cloud.optics = *setting.optics;
    cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = grid;
    cloud.simulation.stepsPerSecond = 10.0;  // with 0.1 s frames: one CA step every frame
    scene_.clouds = {cloud};
    stepping_.emplace(context, scene_, target_.format());
    result_.grid = grid;
    result_.frames = options.frames;
  }

  // Frame `frame` of 0.1 s frames (a step every frame); `measured`: counted, not warm-up.
  void steppingFrame(int frame, bool measured) {
    stepping_->drawFrame(recorder_, target_, scene_.camera, 0.1 * frame);
    recorder_.finish();
    if (!measured) return;
    double total = 0.0;
    for (const engine::ScopeTime& pass : recorder_.lastTimings()) {
      if (!samples_.count(pass.name)) result_.passes.push_back(pass.name);
      samples_[pass.name].push_back(pass.milliseconds);
      total += pass.milliseconds;
    }
    // Inside the "clouds" pass (the module's timestamps, a frame behind): in the breakdown, not in the total.
    for (const vkclouds::PassTime& pass : stepping_->clouds().lastFrameTimes()) {
      const std::string name = "  " + pass.name;
      if (!samples_.count(name)) result_.passes.push_back(name);
      samples_[name].push_back(pass.milliseconds);
    }
    totals_.push_back(total);
  }

  // Frame `frame` of the same cloud and view on a 60 Hz clock: the CA steps in one frame of six, so the
  // statistic is the median over windows of six frames.
  void realTimeFrame(int frame, bool measured) {
    if (!realTime_) {  // the stepping frames are over (finish() waited for them): their renderer's memory goes
      stepping_.reset();
      realTime_.emplace(context_, scene_, target_.format());
    }
    realTime_->drawFrame(recorder_, target_, scene_.camera, frame / 60.0);
    recorder_.finish();
    if (!measured) return;
    realTimes_.push_back(frameTime(recorder_.lastTimings()));
  }

  FrameBenchResult result() {
    for (auto& [name, values] : samples_) result_.passMs[name] = median(values);
    result_.frameMs = median(totals_);
    // The 60 Hz frames one by one, and as the means of whole windows of six (a step interval).
    std::vector<double> singles, clouds, windows;
    for (const FrameTime& t : realTimes_) {
      singles.push_back(t.all);
      clouds.push_back(t.clouds);
      if (singles.size() % 6 == 0) windows.push_back(std::accumulate(singles.end() - 6, singles.end(), 0.0) / 6.0);
    }
    result_.realTimeFrameMs = median(windows);
    result_.realTimeMedianMs = median(singles);
    result_.realTimeWorstMs = singles.empty() ? 0.0 : *std::max_element(singles.begin(), singles.end());
    result_.realTimeCloudsMs = median(clouds);
    result_.realTimeCloudsWorstMs = cloudsWorstMs(realTimes_);
    return result_;
  }

 private:
  engine::GpuContext& context_;
  sky_scene::SceneSettings scene_;
  engine::HeadlessTarget target_;
  engine::FrameRecorder recorder_;
  std::optional<sky_scene::SkyRenderer> stepping_, realTime_;
  FrameBenchResult result_;
  // The machine is shared and noisy: medians, per pass and of the frame totals.
  std::map<std::string, std::vector<double>> samples_;
  std::vector<double> totals_;
  std::vector<FrameTime> realTimes_;  // the 60 Hz frames'
};

}  // namespace

std::vector<FrameBenchResult> benchmarkFramesInTurn(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options,
                                                    const std::vector<FrameSetting>& settings) {
  std::vector<std::unique_ptr<FrameRun>> runs;
  for (const FrameSetting& setting : settings) runs.push_back(std::make_unique<FrameRun>(context, grid, options, setting));
  const int steppingFrames = options.warmup + options.frames, realTimeFrames = options.warmup + 60;
  engine::ProgressLine progress(std::to_string(grid) + "^3: frames", static_cast<uint64_t>(steppingFrames + realTimeFrames));
  for (int frame = 0; frame < steppingFrames; ++frame) {
    for (auto& run : runs) run->steppingFrame(frame, frame >= options.warmup);
    progress.update(frame + 1);
  }
  for (int frame = 0; frame < realTimeFrames; ++frame) {
    for (auto& run : runs) run->realTimeFrame(frame, frame >= options.warmup);
    progress.update(steppingFrames + frame + 1);
  }
  progress.clear();  // the table follows
  std::vector<FrameBenchResult> results;
  for (auto& run : runs) results.push_back(run->result());
  return results;
}

FrameBenchResult benchmarkFrame(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options,
                                const clouds::CloudQuality& quality) {
  return benchmarkFramesInTurn(context, grid, options, {{quality, std::nullopt}}).front();
}

FrameTime frameTime(const std::vector<engine::ScopeTime>& scopes) {
  FrameTime time;
  for (const engine::ScopeTime& pass : scopes) {
    time.all += pass.milliseconds;
    if (sky_scene::isCloudsScope(pass.name)) time.clouds += pass.milliseconds;
  }
  return time;
}

FrameBenchResult benchmarkFrame(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options) {
  return benchmarkFrame(context, grid, options, clouds::CloudQuality::preset(options.quality));
}

}  // namespace bench
