#pragma once
// Where a cloud's density can ever be non-zero, as a box of voxels: the ray
// march and the composite draw only the pixels this box covers on screen,
// which is the same image (outside it every ray meets no density) for fewer
// pixels. Computed once on the CPU from what the rules allow:
// - vapour appears only inside the shape (p_hum > 0) or where the initial
//   state has it, activation needs vapour at the voxel, and cloud needs
//   activation or cloud at the voxel, so without wind cloud stays within the
//   shape and the initial state's vapour, activation and cloud;
// - wind moves cells downwind (+z) only, so with wind the box reaches the
//   grid's downwind face;
// - smoothing spreads density by the kernel radius, and trilinear sampling
//   reads one voxel further.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "modules/clouds/sim/grid.h"

namespace clouds {

struct CaConfig;
struct CaState;
struct ProbabilityField;

// Voxels [min, max) on each axis; empty when some min >= max.
struct VoxelBox {
  glm::uvec3 min{0u};
  glm::uvec3 max{0u};

  bool empty() const { return min.x >= max.x || min.y >= max.y || min.z >= max.z; }
  // The whole grid.
  static VoxelBox of(const GridSize& size) { return {glm::uvec3(0u), glm::uvec3(size.x, size.y, size.z)}; }
  // Grown by `margin` voxels on every side, within `size`.
  VoxelBox grown(uint32_t margin, const GridSize& size) const;
};

// A simulated cloud's box (see above) for density kernel radius `kernelRadius`.
VoxelBox simulationContent(const CaConfig& config, const ProbabilityField& field, const CaState& initial,
                           uint32_t kernelRadius);
// A fixed density volume's box: its non-zero voxels and one voxel around (trilinear reach).
VoxelBox densityContent(const GridSize& size, const std::vector<float>& density);

}  // namespace clouds
