#include "samples/cloud_bench/frame_bench.h"

#include "engine/platform/executable_path.h"
#include "engine/platform/headless_target.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_renderer.h"

namespace bench {

FrameBenchResult benchmarkFrame(engine::GpuContext& context, uint32_t grid, const FrameBenchOptions& options) {
  sky_scene::SceneSettings scene;
  scene.terrain = engine::executableDirectory() / "terrain.glb";
  scene.quality = clouds::CloudQuality::preset(options.quality);
  clouds::CloudDescription cloud = sky_scene::defaultCloud();
  cloud.simulation.ca.size = {grid, grid, grid};
  cloud.simulation.stepsPerSecond = 10.0;  // with 0.1 s frames: one CA step every frame
  scene.clouds = {cloud};

  engine::HeadlessTarget target(context, {options.width, options.height});
  sky_scene::SkyRenderer renderer(context, scene, target.format());
  engine::FrameRecorder recorder(context);
  FrameBenchResult result;
  result.grid = grid;
  for (int frame = 0; frame < options.warmup + options.frames; ++frame) {
    renderer.drawFrame(recorder, target, scene.camera, 0.1 * frame);
    recorder.finish();
    if (frame < options.warmup) continue;
    double total = 0.0;
    for (const engine::ScopeTime& pass : recorder.lastTimings()) {
      if (!result.passMs.count(pass.name)) result.passes.push_back(pass.name);
      result.passMs[pass.name] += pass.milliseconds / options.frames;
      total += pass.milliseconds;
    }
    result.frameMs += total / options.frames;
  }
  result.frames = options.frames;

  // The same cloud and view on a 60 Hz frame clock: the CA steps in one frame of six.
  sky_scene::SkyRenderer realTime(context, scene, target.format());
  const int frames = std::max(options.frames, 30);
  for (int frame = 0; frame < options.warmup + frames; ++frame) {
    realTime.drawFrame(recorder, target, scene.camera, frame / 60.0);
    recorder.finish();
    if (frame < options.warmup) continue;
    for (const engine::ScopeTime& pass : recorder.lastTimings()) result.realTimeFrameMs += pass.milliseconds / frames;
  }
  return result;
}

}  // namespace bench
