#include "modules/clouds/sim/density_support.h"

#include <algorithm>

#include <glm/glm.hpp>

#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

namespace clouds {

SupportGrid SupportGrid::of(const GridSize& density) {
  SupportGrid grid;
  grid.edge = std::max(4u, (std::max({density.x, density.y, density.z}) + 15) / 16);
  grid.bricks = {(density.x + grid.edge - 1) / grid.edge, (density.y + grid.edge - 1) / grid.edge,
                 (density.z + grid.edge - 1) / grid.edge};
  return grid;
}

std::vector<uint32_t> supportCpu(const std::vector<float>& density, const GridSize& size, const SupportGrid& grid) {
  std::vector<uint32_t> flags(grid.count(), 0);
  const int e = static_cast<int>(grid.edge);
  for (uint32_t bz = 0; bz < grid.bricks.z; ++bz)
    for (uint32_t by = 0; by < grid.bricks.y; ++by)
      for (uint32_t bx = 0; bx < grid.bricks.x; ++bx) {
        const glm::ivec3 b(bx, by, bz);
        const glm::ivec3 lo = glm::max(b * e - 1, glm::ivec3(0));
        const glm::ivec3 hi = glm::min((b + 1) * e + 1, glm::ivec3(size.x, size.y, size.z));
        bool occupied = false;
        for (int z = lo.z; z < hi.z && !occupied; ++z)
          for (int y = lo.y; y < hi.y && !occupied; ++y)
            for (int x = lo.x; x < hi.x && !occupied; ++x) occupied = density[size.index(x, y, z)] > shared::kEmptyDensity;
        flags[grid.bricks.index(bx, by, bz)] = occupied ? 1u : 0u;
      }
  return flags;
}

DensitySupportKernel::DensitySupportKernel(engine::GpuContext& context)
    : pipelines_(context, {"density_support", cloudShader("density_support.comp"), {shared::kSupportWorkgroupSize, 1, 1},
                           sizeof(shared::SupportPush)}) {}

void DensitySupportKernel::record(VkCommandBuffer cmd, VkBufferView stateWords, VkBuffer stateSupport, VkBuffer pairSupport,
                                  const GridSize& size, const BitLayout& layout, const SupportGrid& grid,
                                  uint32_t kernelRadius, bool reset, const VoxelBox& content) const {
  const VoxelBox region = reset ? VoxelBox::of(size) : content;
  if (region.empty()) return;
  shared::SupportPush push{};
  push.size = {size.x, size.y, size.z, grid.bricks.y};
  push.planes = {layout.wordsPerPlane, layout.rowsPerPlane, reset ? 1u : 0u, 0u};
  // The rows of bricks the region touches (each computed along the whole x axis).
  const glm::uvec3 first = region.min / grid.edge, last = (region.max - 1u) / grid.edge;
  push.rows = {first.y, first.z, last.y - first.y + 1u, last.z - first.z + 1u};
  // What the shader fixes, in its constant_id order: a row's words are ORed eight at a time.
  const uint32_t chunkWords = std::min(shared::caWordsPerRow(size.x), 8u);
  const engine::Pipeline& pipeline = pipelines_.get({chunkWords, grid.bricks.x, grid.edge, kernelRadius + 1});
  pipeline.bind(cmd);
  engine::DescriptorWriter(pipeline).texelBuffer(0, stateWords).buffer(1, stateSupport).buffer(2, pairSupport).push(cmd);
  pipeline.push(cmd, push);
  pipeline.dispatch(cmd, push.rows.z * push.rows.w);
}

}  // namespace clouds
