#include "modules/clouds/sim/density_gpu.h"

#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/clouds_interface.h"

namespace clouds {

VkFormat pairFormat(DensityPrecision precision) {
  return precision == DensityPrecision::Half ? VK_FORMAT_R16G16_SFLOAT : VK_FORMAT_R32G32_SFLOAT;
}

uint32_t pairBytes(DensityPrecision precision) { return precision == DensityPrecision::Half ? 4u : 8u; }

uint32_t pairRowLength(const GridSize& size) { return (size.x + 31) / 32 * 32; }

std::size_t pairBufferBytes(const GridSize& size, DensityPrecision precision) {
  return std::size_t{pairRowLength(size)} * size.y * size.z * pairBytes(precision);
}

VkBufferImageCopy pairUploadRegion(const GridSize& size, DensityPrecision precision, const VoxelBox& box) {
  VkBufferImageCopy region{};
  region.bufferOffset = ((VkDeviceSize{box.min.z} * size.y + box.min.y) * pairRowLength(size) + box.min.x) * pairBytes(precision);
  region.bufferRowLength = pairRowLength(size);
  region.bufferImageHeight = size.y;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {static_cast<int32_t>(box.min.x), static_cast<int32_t>(box.min.y), static_cast<int32_t>(box.min.z)};
  region.imageExtent = {box.max.x - box.min.x, box.max.y - box.min.y, box.max.z - box.min.z};
  return region;
}

namespace {
uint32_t shaderFormat(DensityPrecision precision) {
  return precision == DensityPrecision::Half ? shared::kPairHalf : shared::kPairFloat;
}
}  // namespace

DensitySmoothKernel::DensitySmoothKernel(engine::GpuContext& context, std::span<const uint32_t> spirv)
    : pipelines_(context, {spirv.empty() ? "density_smooth" : "density_smooth (given SPIR-V)",
                           spirv.empty() ? cloudShader("density_smooth.comp") : spirv,
                           {shared::kDensityWorkgroupSize, 1, 1},
                           sizeof(shared::DensityPush)}) {}

std::vector<float> densityWeightsData(const DensityKernel& kernel) {
  std::vector<float> data(kernel.radius * kernel.radius + 1, 0.0f);
  for (const KernelClass& c : kernel.classes) {
    const KernelTap& tap = kernel.taps[c.firstTap];
    data[tap.dx * tap.dx + tap.dy * tap.dy + tap.dz * tap.dz] = c.weight;
  }
  return data;
}

void DensitySmoothKernel::record(VkCommandBuffer cmd, VkBufferView stateWords, VkBufferView weights, const Pairs& pairs,
                                 const SupportGrid& grid, const GridSize& size, const BitLayout& layout,
                                 const DensityKernel& kernel, DensityPrecision precision, bool reset,
                                 const VoxelBox& content) const {
  const VoxelBox region = reset ? VoxelBox::of(size) : content;
  if (region.empty()) return;
  shared::DensityPush push{};
  push.size = {size.x, size.y, size.z, 0u};
  push.planes = {layout.wordsPerPlane, layout.rowsPerPlane, reset ? 1u : 0u, 0u};
  push.scale = {kernel.inverseWeightSum, 0.0f, 0.0f, 0.0f};
  push.support = {grid.bricks.x, grid.bricks.y, grid.edge, 0u};
  const uint32_t firstWord = region.min.x / 32, words = (region.max.x + 31) / 32 - firstWord;
  push.regionFirst = {firstWord, region.min.y, region.min.z, 0u};
  push.regionCount = {words, region.max.y - region.min.y, region.max.z - region.min.z, 0u};
  // What the shader fixes, in its constant_id order.
  const engine::Pipeline& pipeline = pipelines_.get({kernel.radius, shaderFormat(precision)});
  pipeline.bind(cmd);
  // The pair buffer is bound under both element types; the shader uses one.
  engine::DescriptorWriter(pipeline)
      .texelBuffer(0, stateWords)
      .texelBuffer(1, weights)
      .buffer(2, pairs.buffer)
      .buffer(3, pairs.buffer)
      .texelBuffer(4, pairs.texels)
      .texelBuffer(5, pairs.support)
      .push(cmd);
  pipeline.push(cmd, push);
  pipeline.dispatch(cmd, push.regionCount.x * push.regionCount.y * push.regionCount.z);
}

DensityBlendKernel::DensityBlendKernel(engine::GpuContext& context)
    : pipelines_(context, {"density_blend", cloudShader("density_blend.comp"), {shared::kBlendWorkgroupSize, 1, 1},
                           sizeof(shared::BlendPush)}) {}

void DensityBlendKernel::record(VkCommandBuffer cmd, VkBuffer pairs, VkBuffer density, const GridSize& size,
                                DensityPrecision precision, float a) const {
  shared::BlendPush push{};
  push.size = {static_cast<uint32_t>(size.voxels()), 0u, size.x, pairRowLength(size)};
  push.blend = {a, 0.0f, 0.0f, 0.0f};
  const engine::Pipeline& pipeline = pipelines_.get({shaderFormat(precision)});
  pipeline.bind(cmd);
  engine::DescriptorWriter(pipeline).buffer(0, pairs).buffer(1, pairs).buffer(2, density).push(cmd);
  pipeline.push(cmd, push);
  pipeline.dispatch(cmd, static_cast<uint32_t>(size.voxels()));
}

}  // namespace clouds
