#include "tools/cloud_bench/temporal_comparison.h"

#include <cstdio>
#include <string>

#include "modules/clouds/render/cloud_quality.h"

namespace bench {

// The same frames with temporal reprojection off, at 1/4 and at 1/16 of the pixels a frame (the preset's own
// setting is the run measured just before, `preset`): the clouds' share of the 60 Hz frames and their worst frame.
nlohmann::json temporalComparison(engine::GpuContext& context, const std::vector<uint32_t>& sizes,
                                  const FrameBenchOptions& options, const std::vector<FrameBenchResult>& preset) {
  std::printf("\nTemporal reprojection, the same frames at 60 Hz (medians; clouds: the module's pass)\n");
  std::printf("%-6s %-9s %10s %10s %8s %10s %10s\n", "grid", "temporal", "frame ms", "worst ms", "worst/m", "clouds ms",
              "clouds/off");
  nlohmann::json json = nlohmann::json::array();
  const clouds::CloudQuality quality = clouds::CloudQuality::preset(options.quality);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    std::vector<FrameBenchResult> runs;
    for (unsigned temporal : {1u, 4u, 16u}) {
      clouds::CloudQuality q = quality;
      q.temporal = temporal;
      runs.push_back(temporal == quality.temporal ? preset[i] : benchmarkFrame(context, sizes[i], options, q));
      const FrameBenchResult& r = runs.back();
      const double overOff = r.realTimeCloudsMs / runs.front().realTimeCloudsMs;
      std::printf("%-6s 1/%-7u %10.2f %10.2f %7.2fx %10.2f %9.2fx\n", (std::to_string(sizes[i]) + "^3").c_str(), temporal,
                  r.realTimeMedianMs, r.realTimeWorstMs, r.realTimeWorstMs / r.realTimeMedianMs, r.realTimeCloudsMs, overOff);
      std::fflush(stdout);
      json.push_back({{"grid", sizes[i]}, {"temporal", temporal}, {"real_time_median_ms", r.realTimeMedianMs},
                      {"real_time_worst_ms", r.realTimeWorstMs}, {"real_time_clouds_ms", r.realTimeCloudsMs},
                      {"clouds_over_off", overOff}});
    }
  }
  return json;
}

}  // namespace bench
