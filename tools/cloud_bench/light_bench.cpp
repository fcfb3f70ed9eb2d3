#include "tools/cloud_bench/light_bench.h"

#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>

#include <glm/gtc/packing.hpp>

#include "engine/gpu/barriers.h"
#include "engine/gpu/image.h"
#include "engine/gpu/transfer.h"
#include "engine/platform/frame_recorder.h"
#include "modules/clouds/light/light_gpu.h"
#include "modules/clouds/light/owned_light_target.h"
#include "modules/clouds/sim/density_gpu.h"
#include "shared/cloud_render_interface.h"

namespace bench {
namespace {

// A lumpy blob filling most of the box: the sweep's cost does not depend on
// the values, only its results do.
std::vector<uint16_t> blobPairs(uint32_t n) {
  std::vector<uint16_t> halves(std::size_t{n} * n * n * 2);
  for (uint32_t z = 0; z < n; ++z)
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x) {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / double(n) - 0.5;
        const double lumps = 0.5 + 0.5 * std::sin(17.0 * p.x) * std::sin(13.0 * p.y + 1.0) * std::sin(11.0 * p.z + 2.0);
        const float density = static_cast<float>(std::exp(-glm::dot(p, p) / 0.06) * lumps);
        const std::size_t i = (std::size_t{z} * n + y) * n + x;
        halves[2 * i] = halves[2 * i + 1] = static_cast<uint16_t>(glm::packHalf1x16(density));
      }
  return halves;
}

struct Sun {
  const char* name;
  double azimuthDegrees, elevationDegrees;
};
// Above (the dominant axis y), low beside (x), and between (neither step integer).
constexpr Sun kSuns[] = {{"az 30 el 70", 30.0, 70.0}, {"az 80 el 12", 80.0, 12.0}, {"az 45 el 35", 45.0, 35.0}};

glm::dvec3 sunDirection(const Sun& sun) {
  const double az = glm::radians(sun.azimuthDegrees), el = glm::radians(sun.elevationDegrees);
  return {std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az)};
}

// |light - exact march| at every 7th cell along each axis: largest and mean.
std::pair<double, double> errorAgainstExact(const std::vector<float>& light, const std::vector<float>& density, uint32_t grid,
                                            const clouds::GridSize& lightSize, const clouds::LightSweepParams& params) {
  double worst = 0.0, sum = 0.0;
  int count = 0;
  for (uint32_t z = 3; z < lightSize.z; z += 7)
    for (uint32_t y = 3; y < lightSize.y; y += 7)
      for (uint32_t x = 3; x < lightSize.x; x += 7) {
        const glm::dvec3 uvw = (glm::dvec3(x, y, z) + 0.5) / glm::dvec3(lightSize.x, lightSize.y, lightSize.z);
        const double exact = clouds::lightAtPointCpu(density, {grid, grid, grid}, params.boxSize, uvw, params.sunDirection,
                                                     params.scattering, 0.25 * params.boxSize.x / grid);
        const double error = std::abs(exact - light[4 * lightSize.index(x, y, z)]);
        worst = std::max(worst, error);
        sum += error;
        ++count;
      }
  return {worst, sum / std::max(count, 1)};
}

}  // namespace

std::vector<LightBenchRow> benchmarkLight(engine::GpuContext& context, uint32_t grid, const LightBenchOptions& options) {
  const engine::Image density(context,
                              engine::ImageDesc::image3D({grid, grid, grid}, clouds::pairFormat(clouds::DensityPrecision::Half),
                                                         VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT),
                              "bench light density");
  const std::vector<uint16_t> pairs = blobPairs(grid);
  engine::uploadToImage(context, density, std::as_bytes(std::span(pairs)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  std::vector<float> values(pairs.size() / 2);  // what the GPU samples, for the exact march
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = glm::unpackHalf1x16(pairs[2 * i]);
  const clouds::GridSize lightSize = clouds::lightGridSize({grid, grid, grid}, options.lightScale);
  clouds::OwnedLightTarget lights[2] = {{context, lightSize, "bench light per slice"}, {context, lightSize, "bench light rays"}};
  const clouds::LightSweepKernel kernel(context);
  const clouds::VisibilityScratch scratch(context, lightSize, "bench visibility scratch");
  engine::FrameRecorder recorder(context, 256);  // timer scopes: three kernels a round

  std::vector<LightBenchRow> rows;
  for (const Sun& sun : kSuns) {
    clouds::LightSweepParams params{lightSize, glm::dvec3(1000.0), sunDirection(sun), clouds::Scattering{}, 1.0f};
    params.scattering.extinction = 0.02;
    params.scattering.multiple = clouds::MultipleScattering::octavesModel();  // Harris's forward scattering, as measured before
    auto sweep = [&](clouds::LightSweepMethod method, const clouds::OwnedLightTarget& into) -> RecordFunction {
      return [&, method, target = into.target()](VkCommandBuffer cmd, int) {
        clouds::LightSweepParams p = params;
        p.method = method;
        kernel.record(cmd, density.view(), target, p);
      };
    };
    // The escape model's whole update: the rays, then the visibility passes.
    const RecordFunction escape = [&, target = lights[1].target()](VkCommandBuffer cmd, int) {
      kernel.record(cmd, density.view(), target, params);
      engine::computeToComputeBarrier(context.vk(), cmd);
      kernel.visibility().record(cmd, density.view(), target.image, scratch, lightSize, params.boxSize, params.scattering.extinction,
                                 params.densityBlend, params.orientation);
    };
    const std::vector<std::vector<double>> times = timeGpuRounds(
        recorder, 2, options.rounds,
        {sweep(clouds::LightSweepMethod::PerSlice, lights[0]), sweep(clouds::LightSweepMethod::Rays, lights[1]), escape});
    LightBenchRow row{grid, lightSize.x, sun.name, summarise(times[0]), summarise(times[1]), summarise(times[2])};
    row.raysOverPerSlice = medianRatio(times[1], times[0]);
    std::tie(row.perSliceWorst, row.perSliceMean) =
        errorAgainstExact(lights[0].read(clouds::LightSweepMethod::PerSlice), values, grid, lightSize, params);
    std::tie(row.raysWorst, row.raysMean) =
        errorAgainstExact(lights[1].read(clouds::LightSweepMethod::Rays), values, grid, lightSize, params);
    rows.push_back(row);
  }
  return rows;
}

void printLight(const std::vector<LightBenchRow>& rows) {
  std::printf("\nLight sweep alone, GPU ms (median, in alternation): one slice per dispatch against rays; "
              "|light - exact march| at every 7th cell; beside them the escape model's whole update (rays and visibility)\n");
  std::printf("%-7s %-6s %-12s %10s %8s %8s %22s %22s %11s\n", "grid", "light", "sun", "per slice", "rays", "speedup",
              "per slice: worst/mean", "rays: worst/mean", "escape");
  for (const LightBenchRow& r : rows)
    std::printf("%-7s %-6s %-12s %10.3f %8.3f %7.2fx %14.4f/%.4f %14.4f/%.4f %11.3f\n", (std::to_string(r.grid) + "^3").c_str(),
                (std::to_string(r.lightEdge) + "^3").c_str(), r.sun.c_str(), r.perSlice.medianMs, r.rays.medianMs,
                1.0 / r.raysOverPerSlice, r.perSliceWorst, r.perSliceMean, r.raysWorst, r.raysMean, r.escape.medianMs);
  std::printf("speedup: the median of per-round ratios.\n");
  // The targets against the per-slice baseline (at least 5x at 64^3, 3x at 256^3): the median over the suns, for
  // the rays alone and for the escape model's whole update (the visibility passes are its own addition).
  for (const auto& [grid, target] : {std::pair{64u, 5.0}, std::pair{256u, 3.0}}) {
    std::vector<double> rays, escape;
    for (const LightBenchRow& r : rows)
      if (r.grid == grid) {
        rays.push_back(1.0 / r.raysOverPerSlice);
        escape.push_back(r.perSlice.medianMs / r.escape.medianMs);
      }
    if (rays.empty()) continue;
    const double raysMedian = summarise(rays).medianMs, escapeMedian = summarise(escape).medianMs;
    std::printf("target at %u^3, at least %.0fx the per-slice sweep: the rays %.2fx (%s), the escape model's update %.2fx (%s)\n",
                grid, target, raysMedian, raysMedian >= target ? "met" : "not met", escapeMedian,
                escapeMedian >= target ? "met" : "not met");
  }
}

nlohmann::json lightJson(const std::vector<LightBenchRow>& rows) {
  nlohmann::json json = nlohmann::json::array();
  for (const LightBenchRow& r : rows)
    json.push_back({{"grid", r.grid}, {"light_edge", r.lightEdge}, {"sun", r.sun}, {"per_slice_ms", r.perSlice.medianMs},
                    {"rays_ms", r.rays.medianMs}, {"escape_update_ms", r.escape.medianMs}, {"speedup", 1.0 / r.raysOverPerSlice},
                    {"per_slice_error", {{"worst", r.perSliceWorst}, {"mean", r.perSliceMean}}},
                    {"rays_error", {{"worst", r.raysWorst}, {"mean", r.raysMean}}}});
  return json;
}

}  // namespace bench
