#include "modules/clouds/sim/density_gpu.h"

#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/clouds_interface.h"

namespace clouds {

DensitySmoothKernel::DensitySmoothKernel(engine::GpuContext& context)
    : pipeline_(engine::createComputePipeline(context, {"density_smooth", cloudShader("density_smooth.comp"),
                                                        {shared::kDensityWorkgroupX, shared::kDensityWorkgroupY, 1},
                                                        sizeof(shared::DensityPush)})) {}

std::vector<float> kernelTapsData(const DensityKernel& kernel) {
  std::vector<float> data;
  for (const KernelTap& t : kernel.taps)
    data.insert(data.end(), {static_cast<float>(t.dx), static_cast<float>(t.dy), static_cast<float>(t.dz), t.weight});
  return data;
}

void DensitySmoothKernel::record(VkCommandBuffer cmd, VkBuffer state, VkBuffer taps, VkImageView smoothed,
                                 const GridSize& size, const BitLayout& layout, const DensityKernel& kernel) const {
  shared::DensityPush push{};
  push.size = {size.x, size.y, size.z, layout.wordsPerRow};
  push.kernel = {static_cast<uint32_t>(kernel.taps.size()), layout.wordsPerPlane, 0u, 0u};
  push.scale = {kernel.inverseWeightSum, 0.0f, 0.0f, 0.0f};
  pipeline_.bind(cmd);
  engine::DescriptorWriter(pipeline_).buffer(0, state).buffer(1, taps).image(2, smoothed).push(cmd);
  pipeline_.push(cmd, push);
  pipeline_.dispatch(cmd, size.x, size.y);
}

DensityBlendKernel::DensityBlendKernel(engine::GpuContext& context)
    : pipeline_(engine::createComputePipeline(context, {"density_blend", cloudShader("density_blend.comp"),
                                                        {shared::kBlendWorkgroupX, shared::kBlendWorkgroupY, 1},
                                                        sizeof(shared::BlendPush)})) {}

void DensityBlendKernel::record(VkCommandBuffer cmd, VkImageView previous, VkImageView current, VkImageView density,
                                const GridSize& size, float a) const {
  shared::BlendPush push{};
  push.size = {size.x, size.y, size.z, 0u};
  push.blend = {a, 0.0f, 0.0f, 0.0f};
  pipeline_.bind(cmd);
  engine::DescriptorWriter(pipeline_).image(0, previous).image(1, current).image(2, density).push(cmd);
  pipeline_.push(cmd, push);
  pipeline_.dispatch(cmd, size.x, size.y);
}

}  // namespace clouds
