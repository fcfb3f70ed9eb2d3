#pragma once
// The density kernels on the GPU, as plain recorders given explicit
// resources (see CaStepKernel): smoothing a bit-packed state into an r32f 3D
// image, and blending two of those into the rendered density image.
#include <vulkan/vulkan.h>

#include "engine/gpu/pipeline.h"
#include "modules/clouds/sim/density.h"

namespace engine {
class GpuContext;
}

namespace clouds {

class DensitySmoothKernel {
 public:
  explicit DensitySmoothKernel(engine::GpuContext& context);
  // `taps`: the kernel as vec4 (dx, dy, dz, weight), see kernelTapsData().
  void record(VkCommandBuffer cmd, VkBuffer state, VkBuffer taps, VkImageView smoothed, const GridSize& size,
              const BitLayout& layout, const DensityKernel& kernel) const;

 private:
  engine::Pipeline pipeline_;
};

std::vector<float> kernelTapsData(const DensityKernel& kernel);

class DensityBlendKernel {
 public:
  explicit DensityBlendKernel(engine::GpuContext& context);
  // density = (1 - a) previous + a current; previous/current r32f storage, density r16f or r32f storage.
  void record(VkCommandBuffer cmd, VkImageView previous, VkImageView current, VkImageView density, const GridSize& size,
              float a) const;

 private:
  engine::Pipeline pipeline_;
};

}  // namespace clouds
