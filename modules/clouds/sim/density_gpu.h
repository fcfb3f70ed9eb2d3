#pragma once
// The density kernels on the GPU, as plain recorders given explicit
// resources (see CaStepKernel). Smoothing writes each voxel's density pair
// (previous, current): the new value becomes current, the old current
// becomes previous, so consumers blend in time where they sample
// (blendDensityPair in shared/clouds_interface.h) and no per-frame pass is needed.
#include <vulkan/vulkan.h>

#include "engine/gpu/pipeline_variants.h"
#include "modules/clouds/sim/content_bounds.h"
#include "modules/clouds/sim/density.h"
#include "modules/clouds/sim/density_support.h"

namespace engine {
class GpuContext;
}

namespace clouds {

enum class DensityPrecision {
  Half,   // rg16f pairs: half the memory, filters fast (the default)
  Float,  // rg32f pairs: exact, for checks against the CPU
};
VkFormat pairFormat(DensityPrecision precision);
uint32_t pairBytes(DensityPrecision precision);
// Pair buffers hold rows of whole words: x is padded to a multiple of 32.
uint32_t pairRowLength(const GridSize& size);
std::size_t pairBufferBytes(const GridSize& size, DensityPrecision precision);
// The copy of the pairs of `box` from a pair buffer into the pair image (of the grid's size).
VkBufferImageCopy pairUploadRegion(const GridSize& size, DensityPrecision precision, const VoxelBox& box);
// The view format the smoothing reads a pair buffer through (16 bytes a texel:
// four half pairs or two float pairs).
inline constexpr VkFormat kPairTexels = VK_FORMAT_R32G32B32A32_UINT;
// The usage a pair buffer needs: written by the smoothing, read through a texel view.
inline constexpr VkBufferUsageFlags kPairUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;

class DensitySmoothKernel {
 public:
  // `spirv`: another build of density_smooth.comp instead of the embedded one
  // (a benchmark comparing variants), with the same bindings, push constants
  // and specialization constants (0: the kernel radius, 1: the pair format).
  explicit DensitySmoothKernel(engine::GpuContext& context, std::span<const uint32_t> spirv = {});
  // The pairs' own buffer and the views the smoothing reads through.
  struct Pairs {
    VkBuffer buffer = VK_NULL_HANDLE;     // kPairUsage
    VkBufferView texels = VK_NULL_HANDLE;  // kPairTexels view of it: the old pairs are read through it before each write
    // A VK_FORMAT_R32_UINT view of the pair support (DensitySupportKernel) the
    // last support pass wrote for these pairs: words in clear bricks hold
    // (0, 0), are not read, and are written only where the new density is not 0.
    VkBufferView support = VK_NULL_HANDLE;
  };
  // `stateWords`: a kCaUintTexels view of the state; `weights`: a
  // VK_FORMAT_R32_SFLOAT view of densityWeightsData(kernel). The caller
  // declares the pass's access to the pair buffer as a sampled read and a
  // storage write, and to the support as a sampled read. `reset` starts the
  // history: previous = current; it reads neither the pairs nor the support,
  // and smooths the whole grid. Later runs smooth only the words (32 voxels
  // along x) that `content` touches, the cloud's content box: outside it the
  // pairs stay the (0, 0) the reset wrote.
  void record(VkCommandBuffer cmd, VkBufferView stateWords, VkBufferView weights, const Pairs& pairs, const SupportGrid& grid,
              const GridSize& size, const BitLayout& layout, const DensityKernel& kernel, DensityPrecision precision,
              bool reset, const VoxelBox& content) const;

 private:
  // One per kernel radius and pair format (specialization constants: the
  // shader unrolls the kernel's taps and compiles one format's stores).
  engine::PipelineVariants<engine::ComputePipelineDesc> pipelines_;
};

// The kernel's weights as the smoothing reads them (a VK_FORMAT_R32_SFLOAT
// view): one per squared distance 0 .. radius^2, the weight of its class (0
// where no tap lies).
std::vector<float> densityWeightsData(const DensityKernel& kernel);

class DensityBlendKernel {
 public:
  explicit DensityBlendKernel(engine::GpuContext& context);
  // density[v] = blendDensityPair(pairs[v], a), a float per voxel (x fastest, unpadded).
  void record(VkCommandBuffer cmd, VkBuffer pairs, VkBuffer density, const GridSize& size, DensityPrecision precision,
              float a) const;

 private:
  engine::PipelineVariants<engine::ComputePipelineDesc> pipelines_;  // one per pair format
};

}  // namespace clouds
