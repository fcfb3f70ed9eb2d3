// cloud_bench: prints how fast the cloud simulation runs, next to baselines
// measured in the same run (a copy shader moving the same bytes, and a naive
// one-word-per-voxel automaton). A benchmark, not a test: it prints numbers.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "engine/cli/checks.h"
#include "engine/gpu/context.h"
#include "engine/core/input_error.h"
#include "engine/platform/file_input.h"
#include "engine/platform/file_output.h"
#include "engine/platform/progress_line.h"
#include "tools/cloud_bench/field_bench.h"
#include "tools/cloud_bench/frame_bench.h"
#include "tools/cloud_bench/light_bench.h"
#include "tools/cloud_bench/frame_comparison.h"
#include "tools/cloud_bench/sim_bench.h"

namespace {

nlohmann::json timingJson(const bench::Timing& t) {
  return {{"median_ms", t.medianMs}, {"min_ms", t.minMs}, {"samples", t.samples}, {"process_cpu_ms", t.cpuMs}};
}

// A --compare-* result, when one was measured.
void printComparison(uint32_t size, const char* kernel, const char* results, const bench::Comparison& c) {
  if (c.file.empty()) return;
  std::printf("\n%u^3 compared %s: %.3f ms against the built-in %.3f ms in alternation: %.4f of its time "
              "(median of per-round ratios); same %s: %s\n",
              size, kernel, c.compared.medianMs, c.builtIn.medianMs, c.comparedOverBuiltIn, results, c.agrees ? "yes" : "no");
}

void printSimulation(const std::vector<bench::SimBenchResult>& results) {
  std::printf("\nCA step and density (default cloud, density radius 1); GPU medians from timestamps\n");
  std::printf("%-6s %8s %9s %9s %9s %8s %11s %9s %8s %9s %8s %9s %8s %7s %9s %9s\n", "grid", "cloud%", "step ms", "rules ms", "Mvox/s",
              "dens ms", "upload ms", "copy ms", "step/cp", "scopy ms", "step/scp", "naive ms", "nv/step", "agree", "cpu step", "cpu dens");
  for (const bench::SimBenchResult& r : results) {
    const double voxels = static_cast<double>(r.size) * r.size * r.size;
    std::printf("%-6s %8.2f %9.3f %9.3f %9.0f %8.3f %11.3f %9.3f %8.2f %9.3f %8.2f %9.3f %8.1f %7s %9.1f %9.1f\n",
                (std::to_string(r.size) + "^3").c_str(), 100.0 * r.cloudFraction, r.gpuStep.medianMs, r.gpuStepRulesOnly.medianMs,
                voxels / r.gpuStep.medianMs / 1e3, r.gpuDensity.medianMs, r.gpuUpload.medianMs, r.copyBaseline.medianMs,
                r.stepOverCopy, r.storageCopyBaseline.medianMs, r.stepOverStorageCopy, r.naiveBaseline.medianMs, r.naiveOverStep, r.naiveAgrees ? "yes" : "NO", r.cpuStep.medianMs,
                r.cpuDensity.medianMs);
  }
  std::printf("\nProcess CPU time per run (lavapipe's threads do the device's work; time the machine gives to other guests does not count)\n");
  std::printf("%-6s %9s %9s %9s %8s %9s %8s\n", "grid", "step ms", "rules ms", "copy ms", "step/cp", "scopy ms", "step/scp");
  for (const bench::SimBenchResult& r : results)
    std::printf("%-6s %9.3f %9.3f %9.3f %8.2f %9.3f %8.2f\n", (std::to_string(r.size) + "^3").c_str(), r.gpuStep.cpuMs,
                r.gpuStepRulesOnly.cpuMs, r.copyBaseline.cpuMs, r.gpuStep.cpuMs / r.copyBaseline.cpuMs,
                r.storageCopyBaseline.cpuMs, r.gpuStep.cpuMs / r.storageCopyBaseline.cpuMs);
  for (const bench::SimBenchResult& r : results) {
    printComparison(r.size, "step", "states", r.comparedStep);
    printComparison(r.size, "density smoothing", "density pairs", r.comparedDensity);
  }
  std::printf("step/cp: CA step time over the copy baseline's (1.0 = memory bound); nv/step: how many times faster than "
              "the naive shader (both the median of per-round ratios: the step runs in rounds with the rules-only step and "
              "the copy, and again with the naive shader); rules: the same step with every probability 0; dens: smoothing into the density pairs, "
              "upload: their copy into the sampled image (both once per CA step, over the cloud's content box after a first whole pass, as a simulation runs them).\ncopy moves what one step reads and writes: the "
              "state planes in and out, the two event-mask planes and the 64-byte lines of threshold codes its candidates touch; "
              "it reads through a texel-buffer view as the step does, scopy (step/scp) with storage-buffer loads.\n");
}

// Fan et al. 2014, Table 1 (GeForce GTX 550 Ti): frames per second by grid.
const char* paperFps(uint32_t grid) { return grid == 64 ? "70-80" : grid == 128 ? "~30" : grid == 256 ? "<10" : "-"; }

void printFrames(const std::vector<bench::FrameBenchResult>& results, const bench::FrameBenchOptions& options) {
  std::printf("\nFull frame at %ux%u, quality %s, CA at 10 steps/s; median GPU ms per pass with a step every frame\n", options.width,
              options.height, options.quality.c_str());
  for (const bench::FrameBenchResult& r : results) {
    std::printf("%u^3: %.2f ms/frame = %.1f fps stepping every frame; %.2f ms = %.1f fps at 10 steps/s and 60 Hz "
                "frame time (paper: %s fps)\n",
                r.grid, r.frameMs, 1000.0 / r.frameMs, r.realTimeFrameMs, 1000.0 / r.realTimeFrameMs, paperFps(r.grid));
    std::printf("    60 Hz frames one by one: median %.2f ms, worst %.2f ms (%.2fx the median); the clouds' work %.2f ms, "
                "%.0f%% of the median frame\n",
                r.realTimeMedianMs, r.realTimeWorstMs, r.realTimeWorstMs / r.realTimeMedianMs, r.realTimeCloudsMs,
                100.0 * r.realTimeCloudsMs / r.realTimeMedianMs);
    for (const std::string& pass : r.passes) std::printf("    %-26s %8.3f\n", pass.c_str(), r.passMs.at(pass));
  }
}

// What the copy baseline (the CA step's memory traffic, copied) moves per second on this machine.
double copyBaselineGBps(engine::GpuContext& context) {
  bench::SimBenchOptions options;
  options.cpu = false;
  options.gpuIterations = 5;
  const bench::SimBenchResult r = bench::benchmarkSimulation(context, 64, options);
  return r.bytesMoved / (r.copyBaseline.medianMs * 1e6);
}

struct KnobVariant {
  std::string knob, value;
  clouds::CloudQuality quality;
};

// Each knob moved alone from the medium preset, then the presets.
std::vector<KnobVariant> knobVariants() {
  using clouds::CloudQuality;
  std::vector<KnobVariant> variants;
  const CloudQuality medium = CloudQuality::preset("medium");
  auto add = [&](std::string knob, std::string value, auto change) {
    CloudQuality q = medium;
    change(q);
    variants.push_back({std::move(knob), std::move(value), q});
  };
  for (double s : {0.5, 1.0, 2.0, 4.0}) add("samples_per_voxel", std::to_string(s).substr(0, 4), [&](CloudQuality& q) { q.samplesPerVoxel = s; });
  for (double s : {0.25, 0.5, 1.0}) add("light_scale", std::to_string(s).substr(0, 4), [&](CloudQuality& q) { q.lightScale = s; });
  for (double s : {0.0, 0.1, 0.5}) add("light_update_interval", std::to_string(s).substr(0, 4), [&](CloudQuality& q) { q.lightUpdateInterval = s; });
  for (unsigned r : {0u, 1u, 2u, 3u}) add("density_radius", std::to_string(r), [&](CloudQuality& q) { q.densityRadius = r; });
  for (double s : {0.5, 1.0}) add("render_scale", std::to_string(s).substr(0, 3), [&](CloudQuality& q) { q.renderScale = s; });
  for (bool j : {true, false}) add("jitter", j ? "on" : "off", [&](CloudQuality& q) { q.jitter = j; });
  for (unsigned t : {1u, 4u, 16u}) add("temporal", "1/" + std::to_string(t), [&](CloudQuality& q) { q.temporal = t; });
  for (unsigned n : {1u, 3u}) add("light_update_frames", std::to_string(n), [&](CloudQuality& q) { q.lightUpdateFrames = n; });
  for (const char* preset : {"low", "medium", "high", "ultra"}) variants.push_back({"preset", preset, CloudQuality::preset(preset)});
  return variants;
}

// With --validation: the message count, and exit code 1 if there was any.

}  // namespace

int main(int argc, char** argv) {
  std::vector<uint32_t> sizes = {64, 128, 256};
  std::string jsonFile, device;
  bench::SimBenchOptions options;
  bool noCpu = false, frame = false, knobs = false, field = false, light = false;
  bench::FrameBenchOptions frameOptions;
  bench::FieldBenchOptions fieldOptions;
  fieldOptions.scene = VKCLOUDS_SCENES_DIR "/cumulus_field.json";
  CLI::App app{"cloud_bench: cloud simulation timings with same-run baselines"};
  app.add_option("--sizes", sizes, "cube grid edges")->delimiter(',')->check(CLI::Range(8u, 512u));
  app.add_option("--iterations", options.gpuIterations, "timed GPU runs per kernel")->check(CLI::Range(3, 60));
  app.add_flag("--no-cpu", noCpu, "skip the (slow) CPU oracle timings");
  app.add_option("--rule", options.rule, "neighbour rule of the measured cloud")
      ->check(CLI::IsMember({"dobashi", "dobashi_wind", "fan2014"}));
  app.add_option("--compare-step", options.compareStep,
                 "SPIR-V of a ca_step.comp variant (glslangValidator --target-env vulkan1.3 -I modules/clouds/shaders -I engine/shaders ...) to time "
                 "against the built-in step, in alternation")
      ->check(engine::cli::RegularFile());
  app.add_option("--compare-density", options.compareDensity,
                 "SPIR-V of a density_smooth.comp variant to time against the built-in smoothing, in alternation")
      ->check(engine::cli::RegularFile());
  app.add_option("--t-ext", options.extinctionDelay, "extinction delay of the measured cloud")->check(CLI::Range(0u, 255u));
  app.add_flag("--frame", frame, "measure the full sky-scene frame instead of the simulation kernels");
  app.add_flag("--knobs", knobs, "measure the frame for each quality knob and preset (first --sizes entry)");
  app.add_option("--quality", frameOptions.quality, "--frame: cloud quality preset")
      ->check(CLI::IsMember({"low", "medium", "high", "ultra"}));
  app.add_option("--frames", frameOptions.frames, "--frame: measured frames per grid")->check(CLI::Range(1, 1000));
  app.add_flag("--light", light, "measure the light sweep alone: rays against one slice per dispatch (light scale of --quality)");
  app.add_flag("--field", field, "measure large scenes: N clouds at equal covered pixels, then --field-scene");
  app.add_option("--field-counts", fieldOptions.counts, "--field: cloud counts (perfect squares)")
      ->delimiter(',')->check(CLI::Range(1u, 4096u));
  app.add_option("--field-simulations", fieldOptions.simulations,
                 "--field: the largest count again, its clouds sharing this many simulations (0: not)")
      ->check(CLI::Range(0u, 4096u));
  app.add_option("--field-repeats", fieldOptions.repeats,
                 "--field: run each scene this many times in turn, each frame timed as the least of its runs (the host's "
                 "load only adds)")
      ->check(CLI::Range(1u, 8u));
  app.add_option("--field-scene", fieldOptions.scene, "--field: a scene file measured after the counts (\"\": none)");
  app.add_option("--json", jsonFile, "also write the results as JSON");
  app.add_option("--device", device, "Vulkan device name filter");
  bool validation = false;
  app.add_flag("--validation", validation, "enable Vulkan validation and synchronization validation (timings then mean little)");
  try {
    engine::cli::refuseEmptyValues(argc, argv, {"--field-scene"});
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cloud_bench: " << e.what() << "\n";
    return 2;
  }
  options.cpu = !noCpu;
  try {
    if (!jsonFile.empty()) engine::checkOutputPath(jsonFile, "--json");  // before minutes of measuring
    if (field && !fieldOptions.scene.empty()) engine::requireRegularFile(fieldOptions.scene, "--field-scene");
    engine::GpuContextOptions contextOptions;
    contextOptions.deviceName = device;
    contextOptions.validation = validation;
    engine::GpuContext context(contextOptions);
    std::cout << "device: " << context.deviceName() << "\n";
    if (knobs) {
      const uint32_t grid = sizes.front();
      std::printf("\nQuality knobs at %u^3, %ux%u: GPU ms per frame, medians (each knob moved alone from medium)\n", grid,
                  frameOptions.width, frameOptions.height);
      std::printf("%-22s %-8s %16s %18s\n", "knob", "value", "stepping ms/frame", "10 steps/s, 60 Hz");
      nlohmann::json json = {{"device", context.deviceName()}, {"grid", grid}, {"knobs", nlohmann::json::array()}};
      // In turn, frame by frame: the costs of all the variants come from the same minutes of this noisy machine.
      const std::vector<KnobVariant> variants = knobVariants();
      std::vector<bench::FrameSetting> settings;
      for (const KnobVariant& v : variants) settings.push_back({v.quality, std::nullopt});
      const std::vector<bench::FrameBenchResult> results = bench::benchmarkFramesInTurn(context, grid, frameOptions, settings);
      for (std::size_t i = 0; i < variants.size(); ++i) {
        const KnobVariant& v = variants[i];
        const bench::FrameBenchResult& r = results[i];
        std::printf("%-22s %-8s %16.2f %18.2f\n", v.knob.c_str(), v.value.c_str(), r.frameMs, r.realTimeFrameMs);
        std::fflush(stdout);
        json["knobs"].push_back({{"knob", v.knob}, {"value", v.value}, {"frame_ms", r.frameMs},
                                 {"real_time_frame_ms", r.realTimeFrameMs}, {"passes_ms", r.passMs}});
      }
      if (!jsonFile.empty()) engine::writeFileAtomically(jsonFile, json.dump(2) + "\n");
      return engine::reportValidation(context, std::cout);
    }
    if (light) {
      bench::LightBenchOptions lightOptions;
      lightOptions.lightScale = clouds::CloudQuality::preset(frameOptions.quality).lightScale;
      std::vector<bench::LightBenchRow> rows;
      engine::ProgressLine progress("light", sizes.size());
      for (std::size_t i = 0; i < sizes.size(); ++i) {
        progress.update(i, "measuring " + std::to_string(sizes[i]) + "^3");
        for (const bench::LightBenchRow& row : bench::benchmarkLight(context, sizes[i], lightOptions)) rows.push_back(row);
      }
      progress.clear();
      bench::printLight(rows);
      const nlohmann::json json = {{"device", context.deviceName()}, {"light_scale", lightOptions.lightScale},
                                   {"light", bench::lightJson(rows)}};
      if (!jsonFile.empty()) engine::writeFileAtomically(jsonFile, json.dump(2) + "\n");
      return engine::reportValidation(context, std::cout);
    }
    if (field) {
      fieldOptions.quality = frameOptions.quality;
      fieldOptions.frames = frameOptions.frames;
      const std::vector<bench::FieldRun> runs = bench::benchmarkFields(context, fieldOptions);
      const nlohmann::json json = {{"device", context.deviceName()}, {"quality", fieldOptions.quality},
                                   {"width", fieldOptions.width}, {"height", fieldOptions.height},
                                   {"frames", fieldOptions.frames}, {"warmup_frames", fieldOptions.warmup},
                                   {"repeats", fieldOptions.repeats},
                                   {"runs", bench::fieldJson(runs)}};
      if (!jsonFile.empty()) engine::writeFileAtomically(jsonFile, json.dump(2) + "\n");
      return engine::reportValidation(context, std::cout);
    }
    if (frame) {
      std::vector<bench::FrameBenchResult> frames;
      nlohmann::json json = {{"device", context.deviceName()}, {"quality", frameOptions.quality},
                             {"width", frameOptions.width}, {"height", frameOptions.height}, {"frames", nlohmann::json::array()}};
      for (uint32_t size : sizes) {
        frames.push_back(bench::benchmarkFrame(context, size, frameOptions));
        const bench::FrameBenchResult& r = frames.back();
        json["frames"].push_back({{"grid", size}, {"frame_ms", r.frameMs}, {"fps", 1000.0 / r.frameMs}, {"real_time_frame_ms", r.realTimeFrameMs},
                                  {"real_time_median_ms", r.realTimeMedianMs}, {"real_time_worst_ms", r.realTimeWorstMs},
                                  {"real_time_worst_over_median", r.realTimeWorstMs / r.realTimeMedianMs},
                                  {"real_time_clouds_ms", r.realTimeCloudsMs},
                                  {"clouds_share", r.realTimeCloudsMs / r.realTimeMedianMs},
                                  {"paper_fps", paperFps(size)}, {"passes_ms", r.passMs}});
      }
      printFrames(frames, frameOptions);
      json["temporal"] = bench::compareFrames(context, sizes, frameOptions, bench::temporalKnob());
      json["light_update_frames"] = bench::compareFrames(context, sizes, frameOptions, bench::lightFramesKnob());
      json["baseline"] = bench::compareFrames(context, sizes, frameOptions, bench::baselineKnob());
      json["light_cell_depth"] = bench::compareFrames(context, sizes, frameOptions, bench::lightCellDepthKnob());
      json["orders_model"] = bench::compareFrames(context, sizes, frameOptions, bench::modelKnob());
      json["targets"] = bench::printFrameTargets(json["temporal"], json["light_update_frames"], json["baseline"],
                                                 clouds::CloudQuality::preset(frameOptions.quality).lightUpdateFrames);
      // The machine's own speed beside its times: the same binary runs 3-4x slower on some machines of this kind.
      const double gbps = copyBaselineGBps(context);
      std::printf("machine baseline: the copy shader moves %.2f GB/s (a 64^3 CA step's traffic, median)\n", gbps);
      json["copy_baseline_gb_per_s"] = gbps;
      if (!jsonFile.empty()) engine::writeFileAtomically(jsonFile, json.dump(2) + "\n");
      return engine::reportValidation(context, std::cout);
    }
    std::vector<bench::SimBenchResult> results;
    std::cout << "cloud: rule " << options.rule << ", t_ext " << options.extinctionDelay << "\n";
    nlohmann::json json = {{"device", context.deviceName()}, {"rule", options.rule}, {"t_ext", options.extinctionDelay},
                           {"simulation", nlohmann::json::array()}};
    engine::ProgressLine progress("simulation", sizes.size());
    for (uint32_t size : sizes) {
      progress.update(results.size(), "measuring " + std::to_string(size) + "^3");
      results.push_back(bench::benchmarkSimulation(context, size, options));
      const bench::SimBenchResult& r = results.back();
      json["simulation"].push_back({{"grid", size}, {"cloud_fraction", r.cloudFraction}, {"gpu_step", timingJson(r.gpuStep)}, {"gpu_step_rules_only", timingJson(r.gpuStepRulesOnly)},
                                    {"gpu_density", timingJson(r.gpuDensity)}, {"gpu_density_upload", timingJson(r.gpuUpload)},
                                    {"copy_baseline", timingJson(r.copyBaseline)}, {"storage_copy_baseline", timingJson(r.storageCopyBaseline)},
                                    {"naive_baseline", timingJson(r.naiveBaseline)},
                                    {"bytes_moved_per_step", r.bytesMoved}, {"naive_agrees", r.naiveAgrees},
                                    {"cpu_step", timingJson(r.cpuStep)}, {"cpu_density", timingJson(r.cpuDensity)},
                                    {"step_over_copy", r.stepOverCopy}, {"step_over_storage_copy", r.stepOverStorageCopy},
                                    {"naive_over_step", r.naiveOverStep}});
      for (const auto& [key, c] : {std::pair{"compared_step", &r.comparedStep}, std::pair{"compared_density", &r.comparedDensity}})
        if (!c->file.empty())
          json["simulation"].back()[key] = {{"file", c->file}, {"compared", timingJson(c->compared)},
                                            {"built_in", timingJson(c->builtIn)}, {"over_built_in", c->comparedOverBuiltIn},
                                            {"same_results", c->agrees}};
    }
    progress.clear();
    printSimulation(results);
    if (!jsonFile.empty()) {
      engine::writeFileAtomically(jsonFile, json.dump(2) + "\n");
      std::cout << "wrote " << jsonFile << "\n";
    }
    return engine::reportValidation(context, std::cout);
  } catch (const engine::InputError& e) {  // bad input, as for a bad flag
    std::cerr << "cloud_bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cloud_bench: error: " << e.what() << "\n";
    return 1;
  }
}
