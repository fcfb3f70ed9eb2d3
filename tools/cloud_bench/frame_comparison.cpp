#include "tools/cloud_bench/frame_comparison.h"

#include <cstdio>
#include <string>

namespace bench {

nlohmann::json compareFrames(engine::GpuContext& context, const std::vector<uint32_t>& sizes, const FrameBenchOptions& options,
                             const FrameKnob& knob) {
  std::printf("\n%s, the same frames at 60 Hz, the settings measured in turn frame by frame\n(medians; clouds: the "
              "module's work, its pass and what it records before the terrain)\n", knob.title.c_str());
  std::printf("(c.worst/m: the slowest frame the clouds make, each frame's clouds' work on the median of the rest, over the "
              "median frame)\n");
  std::printf("%-6s %-9s %10s %10s %10s %8s %10s %11s %10s\n", "grid", knob.column.c_str(), "frame ms", "6-frame ms", "worst ms",
              "worst/m", "clouds ms", "clouds/first", "c.worst/m");
  nlohmann::json json = nlohmann::json::array();
  const FrameSetting preset{clouds::CloudQuality::preset(options.quality), std::nullopt};
  for (uint32_t size : sizes) {
    std::vector<FrameSetting> settings;
    for (unsigned value : knob.values) {
      settings.push_back(preset);
      knob.set(settings.back(), value);
    }
    const std::vector<FrameBenchResult> runs = benchmarkFramesInTurn(context, size, options, settings);
    for (std::size_t v = 0; v < runs.size(); ++v) {
      const unsigned value = knob.values[v];
      const FrameBenchResult& r = runs[v];
      const double overFirst = r.realTimeCloudsMs / runs.front().realTimeCloudsMs;
      std::printf("%-6s %-9s %10.2f %10.2f %10.2f %7.2fx %10.2f %10.2fx %9.2fx\n", (std::to_string(size) + "^3").c_str(),
                  knob.label(value).c_str(), r.realTimeMedianMs, r.realTimeFrameMs, r.realTimeWorstMs,
                  r.realTimeWorstMs / r.realTimeMedianMs, r.realTimeCloudsMs, overFirst, r.realTimeCloudsWorstMs / r.realTimeMedianMs);
      std::fflush(stdout);
      json.push_back({{"grid", size}, {knob.key, value}, {"real_time_median_ms", r.realTimeMedianMs},
                      {"real_time_frame_ms", r.realTimeFrameMs},
                      {"real_time_worst_ms", r.realTimeWorstMs}, {"real_time_clouds_ms", r.realTimeCloudsMs},
                      {"real_time_clouds_worst_ms", r.realTimeCloudsWorstMs},
                      {"clouds_over_first", overFirst}});
    }
  }
  return json;
}

namespace {

const nlohmann::json* rowOf(const nlohmann::json& rows, uint32_t grid, const std::string& knob, unsigned value) {
  for (const nlohmann::json& row : rows)
    if (row.at("grid") == grid && row.at(knob) == value) return &row;
  return nullptr;
}

}  // namespace

nlohmann::json printFrameTargets(const nlohmann::json& temporal, const nlohmann::json& lightFrames, const nlohmann::json& baseline,
                                 unsigned presetLightFrames) {
  std::printf("\nTargets (ratios of this run)\n%-6s %-46s %8s %8s\n", "grid", "", "measured", "at most");
  nlohmann::json json = nlohmann::json::array();
  auto row = [&](uint32_t grid, const std::string& what, double value, double target) {
    std::printf("%-6s %-46s %7.2fx %7.2fx %s\n", (std::to_string(grid) + "^3").c_str(), what.c_str(), value, target,
                value <= target ? "met" : "not met");
    json.push_back({{"grid", grid}, {"target", what}, {"measured", value}, {"at_most", target}, {"met", value <= target}});
  };
  for (const nlohmann::json& off : temporal) {
    if (off.at("temporal") != 1u) continue;
    const uint32_t grid = off.at("grid");
    if (const nlohmann::json* quarter = rowOf(temporal, grid, "temporal", 4u))
      row(grid, "clouds' share, temporal 1/4 against off", quarter->at("clouds_over_first").get<double>(), 0.35);
    if (const nlohmann::json* preset = rowOf(lightFrames, grid, "light_update_frames", presetLightFrames)) {
      row(grid, "worst frame over the median (the preset)",
          preset->at("real_time_worst_ms").get<double>() / preset->at("real_time_median_ms").get<double>(), 1.5);
      row(grid, "  the same, the host's passes at their median",
          preset->at("real_time_clouds_worst_ms").get<double>() / preset->at("real_time_median_ms").get<double>(), 1.5);
    }
    const nlohmann::json* before = rowOf(baseline, grid, "baseline", 0u);
    const nlohmann::json* after = rowOf(baseline, grid, "baseline", 1u);
    // The mean over a step interval's frames, not the median: a whole update on one frame of six leaves the
    // median alone, while spread over frames it shows in every one.
    if (before && after && (grid == 64 || grid == 256))
      row(grid, "6-frame mean, the preset over the baseline",
          after->at("real_time_frame_ms").get<double>() / before->at("real_time_frame_ms").get<double>(),
          grid == 64 ? 1.0 / 2.0 : 1.0 / 3.0);
  }
  return json;
}

FrameKnob temporalKnob() {
  return {"Temporal reprojection", "temporal", "temporal", {1u, 4u, 16u},
          [](FrameSetting& s, unsigned v) { s.quality.temporal = v; },
          [](unsigned v) { return "1/" + std::to_string(v); }};
}

FrameKnob lightFramesKnob() {
  return {"Light updates whole (1) or spread over frames (0: as the update budget needs)", "light frames", "light_update_frames",
          {1u, 0u, 3u, 6u},
          [](FrameSetting& s, unsigned v) { s.quality.lightUpdateFrames = v; },
          [](unsigned v) { return v == 0 ? std::string("0 (auto)") : std::to_string(v); }};
}

FrameKnob lightCellDepthKnob() {
  return {"A large grid's light coarsened while its cells stay within the preset's optical depths, and the light scale alone",
          "light cell depth", "light_cell_depth", {0u, 1u},
          [](FrameSetting& s, unsigned v) {
            if (v == 0) s.quality.lightCellDepth = 0.0;
          },
          [](unsigned v) { return v == 0 ? std::string("0 (off)") : std::string("preset"); }};
}

FrameKnob baselineKnob() {
  return {"The frame before its speed work (baseline: every cloud pixel marched, the light one slice a dispatch, whole) "
          "and the preset", "frame", "baseline", {0u, 1u},
          [](FrameSetting& s, unsigned v) {
            if (v != 0) return;
            s.quality.temporal = 1;
            s.quality.lightSweep = clouds::LightSweepMethod::PerSlice;
            s.quality.lightUpdateFrames = 1;
            s.quality.lightCellDepth = 0.0;  // the light at the light scale's share of any grid
          },
          [](unsigned v) { return v == 0 ? std::string("baseline") : std::string("preset"); }};
}

FrameKnob modelKnob() {
  return {"The scattering model: the escape model alone, and the orders model (the default)", "model", "orders_model", {0u, 1u},
          [](FrameSetting& s, unsigned v) {
            if (v == 0) s.optics = vkclouds::Optics::escapeModel();
          },
          [](unsigned v) { return v == 0 ? std::string("escape") : std::string("orders"); }};
}

}  // namespace bench
