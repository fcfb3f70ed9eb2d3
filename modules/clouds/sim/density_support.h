#pragma once
// Where a cloud's density can be non-zero, one flag per brick of voxels: the
// ray march skips unflagged bricks (empty-space skipping). A brick is flagged
// when density may exceed kEmptyDensity within its one-voxel border (the reach
// of trilinear filtering) in either half of the density pair, so every sample
// the march skips is one it would have ignored anyway: the image is the same.
#include <vector>

#include "engine/gpu/pipeline_variants.h"
#include "modules/clouds/sim/content_bounds.h"
#include "modules/clouds/sim/grid.h"

namespace engine {
class GpuContext;
}

namespace clouds {

struct SupportGrid {
  uint32_t edge = 4;  // voxels per brick side
  GridSize bricks;

  // 4-voxel bricks up to 64 cells an axis, then 16 bricks an axis.
  static SupportGrid of(const GridSize& density);
  std::size_t count() const { return bricks.voxels(); }
};

// From a density on the CPU (static volumes): density > kEmptyDensity.
std::vector<uint32_t> supportCpu(const std::vector<float>& density, const GridSize& size, const SupportGrid& grid);

// From the CA's cld bits on the GPU: a cld bit within the kernel radius + 1
// voxel of the brick. pairSupport = this state's | the previous state's
// (remembered in stateSupport); `reset` starts the history.
class DensitySupportKernel {
 public:
  explicit DensitySupportKernel(engine::GpuContext& context);
  // `stateWords`: a kCaUintTexels view of the state. A `reset` run computes
  // every brick; later runs only the rows of bricks (along x) that `content`
  // (the cloud's content box) touches: outside them the flags stay the 0 the
  // reset wrote.
  void record(VkCommandBuffer cmd, VkBufferView stateWords, VkBuffer stateSupport, VkBuffer pairSupport, const GridSize& size,
              const BitLayout& layout, const SupportGrid& grid, uint32_t kernelRadius, bool reset,
              const VoxelBox& content) const;

 private:
  // One per grid shape along x and kernel radius (specialization constants).
  engine::PipelineVariants<engine::ComputePipelineDesc> pipelines_;
};

}  // namespace clouds
