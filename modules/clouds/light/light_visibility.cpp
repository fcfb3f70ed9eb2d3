#include "modules/clouds/light/light_visibility.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer_view.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/render/cloud_orientation.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

std::vector<double> lightCellDensities(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                       uint32_t orientation) {
  const glm::dvec3 cells(lightSize.x, lightSize.y, lightSize.z);
  std::vector<double> rho(lightSize.voxels());
  for (uint32_t z = 0; z < lightSize.z; ++z)
    for (uint32_t y = 0; y < lightSize.y; ++y)
      for (uint32_t x = 0; x < lightSize.x; ++x)
        rho[lightSize.index(x, y, z)] =
            sampleDensity(density, densitySize, densityCoordinates((glm::dvec3(x, y, z) + 0.5) / cells, orientation));
  return rho;
}

std::vector<double> visibilityVolumeCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                        const glm::dvec3& boxSize, double extinction, uint32_t orientation) {
  const glm::dvec3 cells(lightSize.x, lightSize.y, lightSize.z);
  const std::vector<double> rho = lightCellDensities(density, densitySize, lightSize, orientation);
  std::vector<double> sum(lightSize.voxels(), 0.0);
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const double depthPerDensity = extinction * boxSize[a] / cells[a];
    for (uint32_t v = 0; v < lightSize[c]; ++v)
      for (uint32_t u = 0; u < lightSize[b]; ++u) {
        auto index = [&](uint32_t j) {
          uint32_t q[3];
          q[a] = j;
          q[b] = u;
          q[c] = v;
          return lightSize.index(q[0], q[1], q[2]);
        };
        double total = 0.0;
        for (uint32_t j = 0; j < lightSize[a]; ++j) total += rho[index(j)];
        double before = 0.0;
        for (uint32_t j = 0; j < lightSize[a]; ++j) {
          const double low = before + 0.5 * rho[index(j)];
          before += rho[index(j)];
          sum[index(j)] += std::exp(-depthPerDensity * low) + std::exp(-depthPerDensity * std::max(total - low, 0.0));
        }
      }
  }
  for (double& s : sum) s /= 6.0;
  return sum;
}

VisibilityScratch::VisibilityScratch(engine::GpuContext& context, const GridSize& lightSize, const std::string& name)
    : buffer_(context,
              {regionBytes(lightSize) + lightSize.voxels() * sizeof(float),
               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
              name),
      texels_(engine::createBufferView(context, buffer_, VK_FORMAT_R32G32_SFLOAT, name + " texels", 0, regionBytes(lightSize))),
      visibilities_(engine::createBufferView(context, buffer_, VK_FORMAT_R32_SFLOAT, name + " visibilities", regionBytes(lightSize),
                                             lightSize.voxels() * sizeof(float))) {}

VkDeviceSize VisibilityScratch::regionBytes(const GridSize& lightSize) {
  return VkDeviceSize{shared::visibilityRegionPair(static_cast<uint32_t>(lightSize.voxels()), lightSize.y * lightSize.z)} * 2 *
         sizeof(float);
}

engine::Pipeline columnPassPipeline(engine::GpuContext& context, const std::string& kind, std::string_view shader,
                                    uint32_t pushBytes, uint32_t axis) {
  return engine::createComputePipeline(context, {kind + " along " + std::string(1, "xyz"[axis]), cloudShader(shader),
                                                 {shared::kVisibilityWorkgroup, shared::kVisibilityWorkgroup, 1}, pushBytes, {axis}});
}

ColumnRows columnRows(const GridSize& lightSize, uint32_t axis, uint32_t part, uint32_t parts) {
  const uint32_t rows = lightSize[axis == 2 ? 1 : 2], groups = (rows + shared::kVisibilityWorkgroup - 1) / shared::kVisibilityWorkgroup;
  const uint32_t first = part * groups / parts * shared::kVisibilityWorkgroup;
  const uint32_t end = std::min(rows, (part + 1) * groups / parts * shared::kVisibilityWorkgroup);
  return {first, end > first ? end - first : 0};
}

uint32_t columnRowGroups(const GridSize& lightSize) {
  return (std::min(lightSize.y, lightSize.z) + shared::kVisibilityWorkgroup - 1) / shared::kVisibilityWorkgroup;
}

ColumnUnit columnUnitOf(uint32_t unit, const ColumnParts& parts) {
  ColumnUnit u{unit / parts.units(), 0, unit % parts.units()};
  while (u.part >= parts.axis[u.axis]) u.part -= parts.axis[u.axis++];
  return u;
}

void dispatchColumns(const engine::Pipeline& pass, VkCommandBuffer cmd, const GridSize& lightSize, uint32_t axis, ColumnRows rows) {
  if (rows.count > 0) pass.dispatch(cmd, lightSize[axis == 0 ? 1 : 0], rows.count);  // the shader's b, and rows of c
}

namespace {

engine::Pipeline visibilityPass(engine::GpuContext& context, uint32_t axis) {
  return columnPassPipeline(context, "light visibility", "light_visibility.comp", sizeof(shared::LightVisibilityPush), axis);
}

}  // namespace

LightVisibilityKernel::LightVisibilityKernel(engine::GpuContext& context, VkSampler densitySampler)
    : passes_{visibilityPass(context, 0), visibilityPass(context, 1), visibilityPass(context, 2)}, densitySampler_(densitySampler) {}

void LightVisibilityKernel::record(VkCommandBuffer cmd, VkImageView densityPairs, VkImageView lightImage,
                                   const VisibilityScratch& scratch, const GridSize& lightSize,
                                   const glm::dvec3& boxSize, double extinction, float densityBlend, uint32_t orientation,
                                   uint32_t first, uint32_t count, const ColumnParts& parts) const {
  const uint32_t end = std::min(parts.units(), first + count);
  for (uint32_t unit = first; unit < end; ++unit) {
    const auto [set, axis, part] = columnUnitOf(unit, parts);
    // The next axis reads what the last wrote to the scratch buffer (the parts of one share no column).
    if (unit > first && part == 0) engine::computeToComputeBarrier(passes_[0].context().vk(), cmd);
    const engine::Pipeline& pass = passes_[axis];
    pass.bind(cmd);
    engine::DescriptorWriter(pass)
        .image(0, densityPairs, densitySampler_)
        .image(1, lightImage)
        .buffer(2, scratch.buffer().get())
        .texelBuffer(3, scratch.texels())
        .push(cmd);
    auto depthPerDensity = [&](uint32_t along) { return static_cast<float>(extinction * boxSize[along] / lightSize[along]); };
    shared::LightVisibilityPush push{};
    push.size = {lightSize.x, lightSize.y, lightSize.z, orientation};
    push.optics = {depthPerDensity(axis), densityBlend, depthPerDensity(0), 0.0f};
    const ColumnRows rows = columnRows(lightSize, axis, part, parts.axis[axis]);
    push.rows = {rows.first, 0u, 0u, 0u};
    pass.push(cmd, push);
    dispatchColumns(pass, cmd, lightSize, axis, rows);
  }
}

}  // namespace clouds
