#include "modules/clouds/light/light_orders.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer_view.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

namespace {

// The iterations of scatteringOrdersCpu with the light arriving once `perUnit` times `arriving`.
std::vector<double> ordersCpu(const std::vector<double>& rho, const std::vector<double>& arriving, double perUnit,
                              const GridSize& lightSize, const glm::dvec3& boxSize, double extinction, double albedo,
                              uint32_t iterations, std::vector<double> start) {
  std::vector<double> x = start.empty() ? std::vector<double>(lightSize.voxels(), 0.0) : std::move(start);
  std::vector<double> source(lightSize.voxels()), sum(lightSize.voxels());
  for (uint32_t iteration = 0; iteration < iterations; ++iteration) {
    for (std::size_t i = 0; i < source.size(); ++i) source[i] = albedo * (perUnit * arriving[i] + x[i]);
    std::fill(sum.begin(), sum.end(), 0.0);
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const double depthPerDensity = extinction * boxSize[a] / lightSize[a];
      for (uint32_t v = 0; v < lightSize[c]; ++v)
        for (uint32_t u = 0; u < lightSize[b]; ++u)
          for (int direction : {1, -1}) {
            double carried = 0.0;
            for (uint32_t k = 0; k < lightSize[a]; ++k) {
              uint32_t q[3];
              q[a] = direction > 0 ? k : lightSize[a] - 1 - k;
              q[b] = u;
              q[c] = v;
              const std::size_t i = lightSize.index(q[0], q[1], q[2]);
              const double half = std::exp(-0.5 * depthPerDensity * rho[i]), whole = half * half;
              sum[i] += carried * half + source[i] * (1.0 - half);
              carried = carried * whole + source[i] * (1.0 - whole);
            }
          }
    }
    const double relaxation = static_cast<double>(shared::kOrdersOverRelaxation);  // as the z pass moves X
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::max(0.0, x[i] + relaxation * (sum[i] / 6.0 - x[i]));
  }
  return x;
}

}  // namespace

std::vector<double> scatteringOrdersCpu(const std::vector<double>& rho, const std::vector<double>& light, const GridSize& lightSize,
                                        const glm::dvec3& boxSize, double extinction, double albedo, uint32_t iterations,
                                        std::vector<double> start) {
  return ordersCpu(rho, light, 1.0 / (4.0 * std::numbers::pi), lightSize, boxSize, extinction, albedo, iterations, std::move(start));
}

std::vector<double> skyOrdersCpu(const std::vector<double>& rho, const std::vector<double>& visibility, const GridSize& lightSize,
                                 const glm::dvec3& boxSize, double extinction, double albedo, uint32_t iterations,
                                 std::vector<double> start) {
  return ordersCpu(rho, visibility, 1.0, lightSize, boxSize, extinction, albedo, iterations, std::move(start));
}

std::vector<double> firstLightOrdersCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                        const glm::dvec3& boxSize, const Scattering& scattering, const std::vector<double>& light,
                                        uint32_t orientation) {
  if (scattering.multiple.model != ScatteringModel::Orders) return {};
  return scatteringOrdersCpu(lightCellDensities(density, densitySize, lightSize, orientation), light, lightSize, boxSize,
                             scattering.extinction, scattering.albedo, firstLightOrders(lightSize, 1));
}

std::vector<double> firstLightSkyOrdersCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                           const glm::dvec3& boxSize, const Scattering& scattering,
                                           const std::vector<double>& visibility, uint32_t orientation) {
  if (scattering.multiple.model != ScatteringModel::Orders) return {};
  return skyOrdersCpu(lightCellDensities(density, densitySize, lightSize, orientation), visibility, lightSize, boxSize,
                      scattering.extinction, scattering.albedo, firstLightOrders(lightSize, 1));
}

double ordersIterationMs(const GridSize& lightSize) {
  // Log-linear in the cells between the two sizes measured: 2^15 cells (32^3) and 2^21 (128^3).
  const double cells = static_cast<double>(lightSize.voxels());
  const double between = std::clamp((std::log2(std::max(cells, 1.0)) - 15.0) / 6.0, 0.0, 1.0);
  return cells * (15.0 + 14.0 * between) * 1e-6 + 3 * 0.06;
}

uint32_t firstLightOrders(const GridSize& lightSize, uint32_t perUpdate) {
  const auto fit = static_cast<uint32_t>(kFirstLightOrdersMs / ordersIterationMs(lightSize));
  return std::max(perUpdate, std::min(kFirstLightOrders, fit));
}

OrdersBuffer::OrdersBuffer(engine::GpuContext& context, const GridSize& lightSize, const std::string& name)
    : buffer_(context,
              {lightSize.voxels() * 4 * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
              name),
      texels_(engine::createBufferView(context, buffer_, VK_FORMAT_R32G32B32A32_SFLOAT, name + " texels")) {}

namespace {

engine::Pipeline ordersPass(engine::GpuContext& context, uint32_t axis) {
  return columnPassPipeline(context, "light orders", "light_orders.comp", sizeof(shared::LightOrdersPush), axis);
}

}  // namespace

LightOrdersKernel::LightOrdersKernel(engine::GpuContext& context)
    : passes_{ordersPass(context, 0), ordersPass(context, 1), ordersPass(context, 2)} {}

void LightOrdersKernel::record(VkCommandBuffer cmd, VkImageView lightImage, VkImageView skyImage, const VisibilityScratch& scratch,
                               const OrdersBuffer& orders, const Params& params, uint32_t first, uint32_t count,
                               const ColumnParts& parts) const {
  const GridSize& size = params.lightSize;
  for (uint32_t unit = first; unit < first + count; ++unit) {
    const auto [iteration, axis, part] = columnUnitOf(unit, parts);
    // Each pass reads the last one's sums (the parts of one share no column).
    if (unit > first && part == 0) engine::computeToComputeBarrier(passes_[0].context().vk(), cmd);
    const engine::Pipeline& pipeline = passes_[axis];
    pipeline.bind(cmd);
    engine::DescriptorWriter(pipeline)
        .image(0, lightImage)
        .texelBuffer(1, scratch.texels())
        .buffer(2, orders.buffer().get())
        .image(3, skyImage)
        .texelBuffer(4, scratch.visibilities())
        .texelBuffer(5, orders.texels())
        .push(cmd);
    shared::LightOrdersPush push{};
    push.size = {size.x, size.y, size.z, 0u};
    const ColumnRows rows = columnRows(size, axis, part, parts.axis[axis]);
    push.rows = {rows.first, 0u, 0u, 0u};
    const bool fromZero = params.fresh && iteration == 0;
    push.optics = {static_cast<float>(params.extinction * params.boxSize[axis] / size[axis]),
                   static_cast<float>(params.albedo / (4.0 * std::numbers::pi)), fromZero ? 0.0f : static_cast<float>(params.albedo),
                   static_cast<float>(params.albedo)};
    pipeline.push(cmd, push);
    dispatchColumns(pipeline, cmd, size, axis, rows);
  }
}

}  // namespace clouds
