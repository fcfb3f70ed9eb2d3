#include "tools/cloud_bench/field_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <span>

#include "engine/core/input_error.h"
#include "engine/platform/executable_path.h"
#include "engine/platform/headless_target.h"
#include "engine/platform/progress_line.h"
#include "modules/clouds/api/conversion.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "samples/sky_scene/scene_loader.h"
#include "samples/sky_scene/sky_options.h"
#include "tools/cloud_bench/frame_bench.h"

namespace bench {

sky_scene::SceneSettings equalCoverageScene(uint32_t count, const vkclouds::Quality& quality, uint32_t simulations) {
  const auto side = static_cast<uint32_t>(std::lround(std::sqrt(static_cast<double>(count))));
  if (side * side != count) throw engine::InputError("--field-counts: " + std::to_string(count) + " is not a perfect square");
  sky_scene::SceneSettings scene;
  scene.terrain = engine::executableDirectory() / "terrain.glb";
  scene.quality = quality;
  const vkclouds::CloudDesc whole = sky_scene::defaultCloud();
  // Equal cells in all: a cloud has 1/N of the default's, at least 8 a side.
  const auto cells = std::max(8u, static_cast<uint32_t>(std::lround(whole.simulation.gridX / std::cbrt(double(count)))));
  const auto sides = static_cast<float>(side);
  const vkclouds::Vec3 size{whole.placement.size.x / sides, whole.placement.size.y / sides, whole.placement.size.z / sides};
  for (uint32_t row = 0; row < side; ++row)
    for (uint32_t column = 0; column < side; ++column) {
      vkclouds::CloudDesc cloud = whole;
      cloud.simulation.gridX = cloud.simulation.gridZ = cells;
      cloud.simulation.gridY = std::max(8u, cells * whole.simulation.gridY / whole.simulation.gridX);
      cloud.simulation.seed = whole.simulation.seed + row * side + column;
      cloud.placement.size = size;
      // A wall facing the camera where the default box stands: the same pixels covered.
      cloud.placement.center = {whole.placement.center.x + size.x * (static_cast<float>(column) + 0.5f - 0.5f * sides),
                                whole.placement.center.y + size.y * (static_cast<float>(row) + 0.5f - 0.5f * sides),
                                whole.placement.center.z};
      scene.densityOf.push_back(simulations == 0 ? row * side + column : (row * side + column) % simulations);
      scene.clouds.push_back(cloud);
    }
  return scene;
}

namespace {

// One scene's renderer and samples, a frame at a time.
class SceneRun {
 public:
  SceneRun(engine::GpuContext& context, std::string name, sky_scene::SceneSettings scene, const FieldBenchOptions& options)
      : scene_(std::move(scene)), options_(options), target_(context, {options.width, options.height}),
        renderer_(context, scene_, target_.format()), recorder_(context) {
    run_.name = std::move(name);
    run_.clouds = static_cast<uint32_t>(scene_.clouds.size());
    for (const vkclouds::CloudDesc& c : scene_.clouds)
      run_.grid = std::max({run_.grid, c.simulation.gridX, c.simulation.gridY, c.simulation.gridZ});
  }

  // Frame `frame` at 60 Hz; counted from the end of the warm-up.
  void frame(int frame) {
    renderer_.drawFrame(recorder_, target_, scene_.camera, frame / 60.0);
    recorder_.finish();
    const FrameTime time = frameTime(recorder_.lastTimings());
    const vkclouds::FrameStats stats = renderer_.clouds().lastFrameStats();
    run_.frameSeriesMs.push_back(time.all);
    run_.cloudsSeriesMs.push_back(time.clouds);
    run_.tinySeries.push_back(stats.tinyClouds);
    run_.lightsSeries.push_back(stats.lightUpdates);
    if (frame < options_.warmup) return;
    const int frames = options_.frames;
    for (const vkclouds::PassTime& kind : renderer_.clouds().lastFrameTimes()) {
      run_.kindMs[kind.name] += kind.milliseconds / frames;
      run_.passesPerFrame += static_cast<double>(kind.count) / frames;
    }
    run_.stepsPerFrame += static_cast<double>(stats.caSteps) / frames;
    run_.lightsPerFrame += static_cast<double>(stats.lightUpdates) / frames;
    run_.deferredPerFrame += static_cast<double>(stats.deferred) / frames;
    run_.culledPerFrame += static_cast<double>(stats.culled) / frames;
    run_.tinyPerFrame += static_cast<double>(stats.tinyClouds) / frames;
  }

  FieldRun result() {
    double askedPerFrame = 0.0;
    for (std::size_t i = 0; i < scene_.clouds.size(); ++i) {  // once a simulation
      const vkclouds::CloudDesc& c = scene_.clouds[i];
      const bool own = i >= scene_.densityOf.size() || scene_.densityOf[i] == i;
      if (own && !c.isStatic && c.simulation.dynamics) askedPerFrame += c.simulation.stepsPerSecond / 60.0;
    }
    run_.stepRate = askedPerFrame > 0.0 ? run_.stepsPerFrame / askedPerFrame : 1.0;
    summarizeFrames(run_, options_.warmup);
    run_.deviceBytes = renderer_.clouds().memory().deviceBytes;
    return run_;
  }

 private:
  sky_scene::SceneSettings scene_;
  const FieldBenchOptions& options_;
  engine::HeadlessTarget target_;
  sky_scene::SkyRenderer renderer_;
  engine::FrameRecorder recorder_;
  FieldRun run_;
};

// Runs of one scene made in turn: each frame as the run that spent least on it (the scenes are deterministic and
// their schedule is of estimated costs, so the runs do the same work; this shared machine's load only adds).
FieldRun leastOf(std::span<const FieldRun> repeats, int warmup) {
  FieldRun least = repeats.front();
  for (const FieldRun& run : repeats.subspan(1))
    if (run.lightsSeries != least.lightsSeries || run.tinySeries != least.tinySeries || run.stepsPerFrame != least.stepsPerFrame)
      throw std::runtime_error("cloud_bench --field-repeats: the runs of '" + least.name + "' did different work");
  for (std::size_t frame = 0; frame < least.frameSeriesMs.size(); ++frame)
    for (const FieldRun& run : repeats.subspan(1))
      if (run.frameSeriesMs[frame] < least.frameSeriesMs[frame]) {
        least.frameSeriesMs[frame] = run.frameSeriesMs[frame];
        least.cloudsSeriesMs[frame] = run.cloudsSeriesMs[frame];
      }
  summarizeFrames(least, warmup);
  return least;
}

}  // namespace

void summarizeFrames(FieldRun& run, int warmup) {
  std::vector<FrameTime> times;
  for (std::size_t frame = static_cast<std::size_t>(warmup); frame < run.frameSeriesMs.size(); ++frame)
    times.push_back({run.frameSeriesMs[frame], run.cloudsSeriesMs[frame]});
  std::vector<double> sorted(run.frameSeriesMs.begin() + warmup, run.frameSeriesMs.end());
  const std::vector<double> clouds(run.cloudsSeriesMs.begin() + warmup, run.cloudsSeriesMs.end());
  run.frameMs = median(sorted);
  std::sort(sorted.begin(), sorted.end());
  run.minMs = sorted.front();
  run.maxMs = sorted.back();
  run.p95Ms = sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)];
  run.cloudsMs = median(clouds);
  run.cloudsWorstMs = cloudsWorstMs(times);
}

std::vector<FieldRun> benchmarkScenesInTurn(engine::GpuContext& context, const std::vector<NamedScene>& scenes,
                                            const FieldBenchOptions& options) {
  std::vector<std::unique_ptr<SceneRun>> runs;
  const uint32_t repeats = std::max(1u, options.repeats);
  for (const NamedScene& s : scenes)
    for (uint32_t repeat = 0; repeat < repeats; ++repeat)
      runs.push_back(std::make_unique<SceneRun>(context, s.name, s.scene, options));
  engine::ProgressLine progress(std::to_string(scenes.size()) + " scenes in turn: frames",
                                static_cast<uint64_t>(options.warmup + options.frames));
  for (int frame = 0; frame < options.warmup + options.frames; ++frame) {
    for (auto& run : runs) run->frame(frame);
    progress.update(frame + 1);
  }
  progress.clear();  // the table takes its place
  std::vector<FieldRun> all, results;
  for (auto& run : runs) all.push_back(run->result());
  for (std::size_t first = 0; first < all.size(); first += repeats)
    results.push_back(leastOf(std::span(all).subspan(first, repeats), options.warmup));
  return results;
}

std::vector<FieldRun> benchmarkFields(engine::GpuContext& context, const FieldBenchOptions& options) {
  const vkclouds::Quality quality = clouds::api::toPublic(clouds::CloudQuality::preset(options.quality));
  std::vector<FieldRun> runs;
  std::printf("\nLarge scenes at %ux%u, quality %s, 60 Hz frames over %d frames (after %d), the scenes in turn frame by "
              "frame%s: GPU ms per frame\n", options.width, options.height, options.quality.c_str(), options.frames, options.warmup,
              options.repeats > 1 ? (", each frame the least of " + std::to_string(options.repeats) + " runs").c_str() : "");
  std::printf("%-20s %6s %5s %8s %15s %6s %5s %7s %8s %7s %6s %5s %7s %8s %6s %8s %9s %7s\n", "scene", "clouds", "grid", "median",
              "range", "worst", "p95", "c.worst", "clouds", "passes", "steps", "rate", "lights", "deferred", "tiny", "MB", "MB/cloud",
              "x first");
  auto print = [&](const FieldRun& r) {
    const double mb = static_cast<double>(r.deviceBytes) / (1 << 20);
    std::printf("%-20s %6u %5u %8.2f %7.2f-%-7.2f %6.2f %5.2f %7.2f %8.2f %7.1f %6.2f %5.2f %7.2f %8.1f %6.0f %8.1f %9.3f %7.2f\n",
                r.name.c_str(), r.clouds, r.grid, r.frameMs, r.minMs, r.maxMs, r.maxMs / r.frameMs, r.p95Ms / r.frameMs,
                r.cloudsWorstMs / r.frameMs, r.cloudsMs,
                r.passesPerFrame, r.stepsPerFrame, r.stepRate, r.lightsPerFrame, r.deferredPerFrame, r.tinyPerFrame, mb, mb / r.clouds,
                r.frameMs / runs.front().frameMs);
    std::fflush(stdout);
  };
  std::vector<NamedScene> scenes;
  for (uint32_t count : options.counts) scenes.push_back({"equal coverage", equalCoverageScene(count, quality, 0)});
  // The largest count again, its clouds sharing a few simulations (Context::addInstance).
  if (options.simulations > 0 && options.counts.back() > options.simulations)
    scenes.push_back({std::to_string(options.simulations) + " simulations",
                      equalCoverageScene(options.counts.back(), quality, options.simulations)});
  // And each cloud in its own draw: what marching the tiny ones together saves.
  if (quality.tinyCloudPixels > 0.0 && options.counts.back() > 1) {
    vkclouds::Quality apart = quality;
    apart.tinyCloudPixels = 0.0;
    scenes.push_back({"  no tiny batch", equalCoverageScene(options.counts.back(), apart, 0)});
  }
  if (!options.scene.empty()) {
    sky_scene::SceneSettings scene;
    scene.terrain = engine::executableDirectory() / "terrain.glb";
    scene.clouds = {sky_scene::defaultCloud()};
    sky_scene::applySceneFile(options.scene, scene);
    scene.quality = quality;
    scenes.push_back({options.scene.filename().string(), scene});
    scene.quality.interCloudShadows = false;  // what the clouds' shadows on each other cost
    scenes.push_back({"  no inter-cloud", scene});
  }
  runs = benchmarkScenesInTurn(context, scenes, options);
  for (const FieldRun& run : runs) print(run);
  std::printf("median: of the frames' summed GPU passes; worst, p95: slowest and 95th percentile frame / median;\n"
              "c.worst: the slowest frame the clouds make (each frame's clouds' work on the median of the rest) / median;\n"
              "clouds: the module's work (its pass, and its steps, lights and shadow map recorded before the terrain);\n"
              "passes, steps, lights, deferred, tiny: the module's per frame (mean; tiny: clouds marched together from\n"
              "their coarse copies); rate: steps run / steps the clouds' rates ask for; x first: median against the first row\n");
  return runs;
}

nlohmann::json fieldJson(const std::vector<FieldRun>& runs) {
  nlohmann::json json = nlohmann::json::array();
  for (const FieldRun& r : runs)
    json.push_back({{"scene", r.name}, {"clouds", r.clouds}, {"grid", r.grid}, {"frame_ms", r.frameMs},
                    {"min_frame_ms", r.minMs}, {"max_frame_ms", r.maxMs}, {"worst_over_median", r.maxMs / r.frameMs},
                    {"p95_over_median", r.p95Ms / r.frameMs}, {"clouds_worst_over_median", r.cloudsWorstMs / r.frameMs},
                    {"clouds_pass_ms", r.cloudsMs}, {"module_passes_per_frame", r.passesPerFrame},
                    {"ca_steps_per_frame", r.stepsPerFrame}, {"step_rate", r.stepRate},
                    {"light_updates_per_frame", r.lightsPerFrame},
                    {"deferred_per_frame", r.deferredPerFrame}, {"culled_per_frame", r.culledPerFrame}, {"tiny_per_frame", r.tinyPerFrame},
                    {"pass_kinds_ms", r.kindMs}, {"device_bytes", r.deviceBytes},
                    {"device_bytes_per_cloud", r.deviceBytes / std::max(1u, r.clouds)},
                    {"over_first", r.frameMs / runs.front().frameMs}, {"frame_ms_series", r.frameSeriesMs},
                    {"clouds_ms_series", r.cloudsSeriesMs}, {"tiny_series", r.tinySeries},
                    {"light_updates_series", r.lightsSeries}});
  return json;
}

}  // namespace bench
