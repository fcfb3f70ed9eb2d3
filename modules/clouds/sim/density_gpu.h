#pragma once
// The density kernels on the GPU, as plain recorders given explicit
// resources (see CaStepKernel). Smoothing writes each voxel's density pair
// (previous, current): the new value becomes current, the old current
// becomes previous, so consumers blend in time where they sample
// (blendDensityPair in shared/clouds_interface.h) and no per-frame pass is needed.
#include <vulkan/vulkan.h>

#include "engine/gpu/pipeline.h"
#include "modules/clouds/sim/density.h"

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
// The view format the smoothing reads a pair buffer through (16 bytes a texel:
// four half pairs or two float pairs).
inline constexpr VkFormat kPairTexels = VK_FORMAT_R32G32B32A32_UINT;
// The usage a pair buffer needs: written by the smoothing, read through a texel view.
inline constexpr VkBufferUsageFlags kPairUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;

class DensitySmoothKernel {
 public:
  // `spirv`: another build of density_smooth.comp instead of the embedded one
  // (a benchmark comparing variants), with the same bindings and push constants.
  explicit DensitySmoothKernel(engine::GpuContext& context, std::span<const uint32_t> spirv = {});
  // `stateWords`: a kCaUintTexels view of the state; `taps`: a
  // VK_FORMAT_R32G32B32A32_SFLOAT view of kernelTapsData(kernel); `pairTexels`:
  // a kPairTexels view of `pairs` (kPairUsage), which the shader reads the old
  // pairs through before it writes them (the caller declares the pass's access
  // to `pairs` as a sampled read and a storage write). `reset` starts the
  // history: previous = current, and nothing is read.
  void record(VkCommandBuffer cmd, VkBufferView stateWords, VkBufferView taps, VkBuffer pairs, VkBufferView pairTexels,
              const GridSize& size, const BitLayout& layout, const DensityKernel& kernel, DensityPrecision precision,
              bool reset) const;

 private:
  engine::Pipeline pipeline_;
};

// The kernel as the shader reads it: vec4 class headers, then vec4 tap offsets.
std::vector<float> kernelTapsData(const DensityKernel& kernel);

class DensityBlendKernel {
 public:
  explicit DensityBlendKernel(engine::GpuContext& context);
  // density[v] = blendDensityPair(pairs[v], a), a float per voxel (x fastest, unpadded).
  void record(VkCommandBuffer cmd, VkBuffer pairs, VkBuffer density, const GridSize& size, DensityPrecision precision,
              float a) const;

 private:
  engine::Pipeline pipeline_;
};

}  // namespace clouds
