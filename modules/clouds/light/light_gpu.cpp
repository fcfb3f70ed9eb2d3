#include "modules/clouds/light/light_gpu.h"

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/cloud_render_interface.h"

namespace clouds {
LightSweepKernel::LightSweepKernel(engine::GpuContext& context)
    : pipeline_(engine::createComputePipeline(context, {"light_sweep", cloudShader("light_sweep.comp"),
                                                        {shared::kLightWorkgroupX, shared::kLightWorkgroupY, 1},
                                                        sizeof(shared::LightSweepPush)})),
      densitySampler_(engine::createSampler(context,
                                            {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                             VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, 0.0f,
                                             VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK},
                                            "light sweep density sampler")),
      sunlitSampler_(engine::createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                     VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                           "light sweep sunlit sampler")),
      fullSun_(context,
               engine::ImageDesc::image2D(1, 1, VK_FORMAT_R8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT),
               "light sweep full sun") {
  const std::byte white[] = {std::byte{255}};
  engine::uploadToImage(context, fullSun_, white, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

namespace {

// The sunlit map's (u, v) as affine functions of a point in light cells: cell q's
// centre is at boxMin + (q + 0.5) / cells * boxSize in the world.
void sunlitRows(const LightSweepParams& params, shared::LightSweepPush& push) {
  const glm::dvec3 cells(params.lightSize.x, params.lightSize.y, params.lightSize.z);
  const glm::dvec3 metresPerCell = params.boxSize / cells;
  const glm::dvec3 cellZero = params.boxMin + 0.5 * metresPerCell;
  glm::dvec4 rows[2];
  for (int r = 0; r < 2; ++r) {
    const glm::dvec3 world(params.worldToMap[0][r], params.worldToMap[1][r], params.worldToMap[2][r]);
    rows[r] = glm::dvec4(world * metresPerCell, glm::dot(world, cellZero) + params.worldToMap[3][r]);
  }
  push.sunlitU = glm::vec4(rows[0]);
  push.sunlitV = glm::vec4(rows[1]);
}

}  // namespace

void LightSweepKernel::record(VkCommandBuffer cmd, VkImageView densityPairs, VkBuffer light, VkBufferView lightTexels,
                              const LightSweepParams& params) const {
  const LightSweepGeometry g = LightSweepGeometry::make(params.lightSize, params.boxSize, params.sunDirection);
  const GridSize& size = params.lightSize;
  shared::LightSweepPush push{};
  push.axes = {static_cast<uint32_t>(g.a), static_cast<uint32_t>(g.b), static_cast<uint32_t>(g.c), g.towardsPlus ? 1u : 0u};
  push.step = {static_cast<float>(g.step.x), static_cast<float>(g.step.y), static_cast<float>(g.step.z),
               static_cast<float>(g.segment)};
  const Scattering& s = params.scattering;
  push.optics = {static_cast<float>(s.extinction), static_cast<float>(s.albedo), static_cast<float>(s.forwardFraction()),
                 params.densityBlend};
  push.orientation = glm::uvec4(params.orientation, 0u, 0u, 0u);
  if (params.sunlitMap != VK_NULL_HANDLE) sunlitRows(params, push);  // else the 1x1 map: any coordinates read 1
  pipeline_.bind(cmd);
  engine::DescriptorWriter(pipeline_)
      .image(0, densityPairs, densitySampler_.get())
      .buffer(1, light)
      .texelBuffer(2, lightTexels)
      .image(3, params.sunlitMap != VK_NULL_HANDLE ? params.sunlitMap : fullSun_.view(), sunlitSampler_.get())
      .push(cmd);
  const uint32_t slices = size[g.a];
  for (uint32_t k = 0; k < slices; ++k) {
    const uint32_t slice = g.towardsPlus ? k : slices - 1 - k;
    push.size = {size.x, size.y, size.z, slice};
    pipeline_.push(cmd, push);
    pipeline_.dispatch(cmd, size[g.b], size[g.c]);
    if (k + 1 < slices) engine::computeToComputeBarrier(pipeline_.context().vk(), cmd);  // the next slice reads this one through the texel view
  }
}

}  // namespace clouds
