#include "modules/clouds/sim/content_bounds.h"

#include <algorithm>
#include <functional>

#include "modules/clouds/sim/ca_config.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/probability_field.h"

namespace clouds {
namespace {

// The box of the voxels for which `nonZero(v)` holds.
VoxelBox boxOf(const GridSize& size, const std::function<bool(std::size_t)>& nonZero) {
  VoxelBox box{glm::uvec3(size.x, size.y, size.z), glm::uvec3(0u)};
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        if (!nonZero(size.index(x, y, z))) continue;
        box.min = glm::min(box.min, glm::uvec3(x, y, z));
        box.max = glm::max(box.max, glm::uvec3(x + 1, y + 1, z + 1));
      }
  return box;
}

}  // namespace

VoxelBox VoxelBox::grown(uint32_t margin, const GridSize& size) const {
  if (empty()) return *this;
  const glm::uvec3 extent(size.x, size.y, size.z);
  return {min - glm::min(min, glm::uvec3(margin)), glm::min(max + glm::uvec3(margin), extent)};
}

VoxelBox simulationContent(const CaConfig& config, const ProbabilityField& field, const CaState& initial,
                           uint32_t kernelRadius) {
  VoxelBox box = boxOf(config.size, [&](std::size_t v) {
    return field.growth[v] != 0 || initial.hum[v] != 0 || initial.act[v] != 0 || initial.cld[v] != 0;
  });
  if (box.empty()) return box;
  if (config.wind.enabled) box.max.z = config.size.z;
  return box.grown(kernelRadius + 1, config.size);
}

VoxelBox densityContent(const GridSize& size, const std::vector<float>& density) {
  return boxOf(size, [&](std::size_t v) { return density[v] != 0.0f; }).grown(1, size);
}

}  // namespace clouds
