#include "tools/cloud_bench/frame_bench.h"

#include <algorithm>

#include "engine/platform/executable_path.h"
#include "modules/clouds/api/conversion.h"
#include "engine/platform/headless_target.h"
#include "engine/platform/progress_line.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_renderer.h"

namespace bench {
namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

}  // namespace

FrameBenchResult benchmarkFrame(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options) {
  return benchmarkFrame(context, grid, options, clouds::CloudQuality::preset(options.quality));
}

FrameBenchResult benchmarkFrame(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options,
                                const clouds::CloudQuality& quality) {
  sky_scene::SceneSettings scene;
  scene.terrain = engine::executableDirectory() / "terrain.glb";
  scene.quality = clouds::api::toPublic(quality);
  vkclouds::CloudDesc cloud = sky_scene::defaultCloud();
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = grid;
  cloud.simulation.stepsPerSecond = 10.0;  // with 0.1 s frames: one CA step every frame
  scene.clouds = {cloud};

  engine::HeadlessTarget target(context, {options.width, options.height});
  sky_scene::SkyRenderer renderer(context, scene, target.format());
  engine::FrameRecorder recorder(context);
  FrameBenchResult result;
  result.grid = grid;
  // The machine is shared and noisy: medians, per pass and of the frame totals.
  std::map<std::string, std::vector<double>> samples;
  std::vector<double> totals;
  const int realTimeFrames = options.warmup + 60;
  engine::ProgressLine progress(std::to_string(grid) + "^3: frames",
                                static_cast<uint64_t>(options.warmup + options.frames + realTimeFrames));
  for (int frame = 0; frame < options.warmup + options.frames; ++frame) {
    renderer.drawFrame(recorder, target, scene.camera, 0.1 * frame);
    recorder.finish();
    progress.update(frame + 1);
    if (frame < options.warmup) continue;
    double total = 0.0;
    for (const engine::ScopeTime& pass : recorder.lastTimings()) {
      if (!samples.count(pass.name)) result.passes.push_back(pass.name);
      samples[pass.name].push_back(pass.milliseconds);
      total += pass.milliseconds;
    }
    // Inside the "clouds" pass (the module's timestamps, a frame behind): in the breakdown, not in the total.
    for (const vkclouds::PassTime& pass : renderer.clouds().lastFrameTimes()) {
      const std::string name = "  " + pass.name;
      if (!samples.count(name)) result.passes.push_back(name);
      samples[name].push_back(pass.milliseconds);
    }
    totals.push_back(total);
  }
  for (auto& [name, values] : samples) result.passMs[name] = median(values);
  result.frameMs = median(totals);
  result.frames = options.frames;

  // The same cloud and view on a 60 Hz frame clock: the CA steps in one frame
  // of six, so the statistic is the median over windows of six frames.
  sky_scene::SkyRenderer realTime(context, scene, target.format());
  std::vector<double> windows, singles, cloudsPass;
  double window = 0.0;
  for (int frame = 0; frame < realTimeFrames; ++frame) {
    realTime.drawFrame(recorder, target, scene.camera, frame / 60.0);
    recorder.finish();
    progress.update(options.warmup + options.frames + frame + 1);
    if (frame < options.warmup) continue;
    double single = 0.0, clouds = 0.0;
    for (const engine::ScopeTime& pass : recorder.lastTimings()) {
      single += pass.milliseconds;
      if (sky_scene::isCloudsScope(pass.name)) clouds += pass.milliseconds;
    }
    singles.push_back(single);
    cloudsPass.push_back(clouds);
    window += single / 6.0;
    if ((frame - options.warmup) % 6 == 5) {
      windows.push_back(window);
      window = 0.0;
    }
  }
  progress.clear();  // the table follows
  result.realTimeFrameMs = median(windows);
  result.realTimeMedianMs = median(singles);
  result.realTimeWorstMs = singles.empty() ? 0.0 : *std::max_element(singles.begin(), singles.end());
  result.realTimeCloudsMs = median(cloudsPass);
  return result;
}

}  // namespace bench
