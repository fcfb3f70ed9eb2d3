#pragma once
// The cloud's visibility from each light cell: the mean of the cell's
// transmittances to the box's faces along the six world axes (+-x, +-y,
// +-z), the density sampled at the light cells' centres. How open a point
// is: 1 far from any density, small deep inside. The escape model
// (scattering.h) reads it from the light volume's third channel: light
// scattered near a surface escapes through it, and the sky lights what sees
// it. Per axis, a cell's optical depth towards the low face is the cells
// before it and half its own, towards the high face the rest.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/buffer.h"
#include "engine/gpu/device_handle.h"
#include "engine/gpu/pipeline.h"
#include "modules/clouds/sim/grid.h"

namespace clouds {

// The density at the light cells' centres, as the visibility's x pass samples it; `orientation` as lightVolumeCpu's.
std::vector<double> lightCellDensities(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                       uint32_t orientation = 0);
// The CPU reference, in double precision; `orientation` as lightVolumeCpu's.
std::vector<double> visibilityVolumeCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                        const glm::dvec3& boxSize, double extinction, uint32_t orientation = 0);

// A pass that walks the light grid a column an invocation along world axis `axis` (0-2, light_columns.glsl; the
// axis its specialization constant 0): its pipeline, named `kind` along the axis, and its dispatch over the columns.
engine::Pipeline columnPassPipeline(engine::GpuContext& context, const std::string& kind, std::string_view shader,
                                    uint32_t pushBytes, uint32_t axis);
// Part `part` of `parts` of such a pass: its rows of columns (the invocations' y) from `first` on, whole workgroups
// of them so that no two parts share a column; none where the pass has fewer workgroup rows than parts.
struct ColumnRows {
  uint32_t first = 0, count = 0;
};
ColumnRows columnRows(const GridSize& lightSize, uint32_t axis, uint32_t part = 0, uint32_t parts = 1);
// The fewest workgroup rows of the three passes: the most parts each can take.
uint32_t columnRowGroups(const GridSize& lightSize);
// The units a set of the three axis passes (the visibility's, an orders iteration) is recorded in: each pass in
// parts of its columns.
struct ColumnParts {
  std::array<uint32_t, 3> axis{1, 1, 1};
  uint32_t units() const { return axis[0] + axis[1] + axis[2]; }
};
// Unit `unit` of sets of passes in `parts`: which set, which axis pass, which part of it.
struct ColumnUnit {
  uint32_t set = 0, axis = 0, part = 0;
};
ColumnUnit columnUnitOf(uint32_t unit, const ColumnParts& parts);
// Dispatches `rows` of the pass along `axis` (the shader's first row the push constant's rows.x).
void dispatchColumns(const engine::Pipeline& pass, VkCommandBuffer cmd, const GridSize& lightSize, uint32_t axis, ColumnRows rows);

// The visibility passes' working memory for one light grid, kept from pass to pass (an update spread over frames
// records them on different frames): RG32F texels, per cell its density and a running value (after the z pass
// the light, for the orders' passes), then per column along x its density sum; then (visibilityRegionPair) the
// z pass's visibility, a float a cell, for the orders' passes; 12 bytes a light cell. Written by storage stores,
// read through uniform texel views (an RG32F one of the pairs, an R32F one of the visibilities).
class VisibilityScratch {
 public:
  VisibilityScratch(engine::GpuContext& context, const GridSize& lightSize, const std::string& name);
  const engine::Buffer& buffer() const { return buffer_; }
  VkBufferView texels() const { return texels_.get(); }
  VkBufferView visibilities() const { return visibilities_.get(); }

 private:
  static VkDeviceSize regionBytes(const GridSize& lightSize);  // the pairs', up to the visibilities
  engine::Buffer buffer_;
  engine::DeviceHandle<VkBufferView> texels_, visibilities_;
};

class LightVisibilityKernel {
 public:
  // `densitySampler`: linear, transparent black beyond the grid (the light sweep's), outliving the kernel.
  LightVisibilityKernel(engine::GpuContext& context, VkSampler densitySampler);
  // Writes the third channel of `lightImage` (RGBA32F, lightSize, STORAGE, in GENERAL), the visibility, and the
  // fourth, log2 of the first (at least kMinLight's), keeping the first two; `densityPairs` in
  // SHADER_READ_ONLY_OPTIMAL; `scratch` made for lightSize. Three passes, one dispatch each with barriers between
  // them; `first` and `count` record some of them, in units of the passes' `parts` (columnRows; an update
  // spread over frames records the rest on later frames, in order).
  static constexpr uint32_t kPasses = 3;
  void record(VkCommandBuffer cmd, VkImageView densityPairs, VkImageView lightImage, const VisibilityScratch& scratch,
              const GridSize& lightSize,
              const glm::dvec3& boxSize, double extinction, float densityBlend, uint32_t orientation, uint32_t first = 0,
              uint32_t count = kPasses, const ColumnParts& parts = {}) const;

 private:
  engine::Pipeline passes_[3];  // along x, y, z (the pass a specialization constant)
  VkSampler densitySampler_;
};

}  // namespace clouds
