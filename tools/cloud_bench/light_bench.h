#pragma once
// The light volume's sweep alone: the rays (the module's) against the
// one-slice-per-dispatch baseline in alternation, on the same density and
// sun, and how far each is from the exact march (lightAtPointCpu) at a
// sample of cells; beside them the escape model's whole update (the rays
// and the visibility passes).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/gpu/context.h"
#include "tools/cloud_bench/gpu_timing.h"

namespace bench {

struct LightBenchRow {
  uint32_t grid = 0;       // density cube edge
  uint32_t lightEdge = 0;  // light cube edge at the light scale
  std::string sun;         // which of the suns (its azimuth/elevation)
  Timing perSlice, rays;
  Timing escape;  // the escape model's update: the rays into the visibility's scratch, then its passes
  double raysOverPerSlice = 0.0;  // median of per-round ratios
  // |GPU light - exact march| at the sampled cells: largest and mean.
  double perSliceWorst = 0.0, perSliceMean = 0.0, raysWorst = 0.0, raysMean = 0.0;
};

struct LightBenchOptions {
  double lightScale = 0.5;  // the medium preset's
  int rounds = 9;
};

std::vector<LightBenchRow> benchmarkLight(engine::GpuContext& context, uint32_t grid, const LightBenchOptions& options);

void printLight(const std::vector<LightBenchRow>& rows);
nlohmann::json lightJson(const std::vector<LightBenchRow>& rows);

}  // namespace bench
