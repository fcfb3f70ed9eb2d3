#include "modules/clouds/light/light_gpu.h"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/cloud_render_interface.h"

namespace clouds {
namespace {

// A sweep kernel for each count of a step's density samples (specialization constant 0), and for the rays whether
// a sunlit map is read (1; none: the per-slice sweep, which always reads it).
std::array<engine::Pipeline, shared::kMaxLightStepSamples> sweepPipelines(engine::GpuContext& context, const std::string& name,
                                                                          const char* shader, glm::uvec3 workgroup,
                                                                          std::optional<uint32_t> sunlit) {
  auto make = [&](uint32_t samples) {
    std::vector<uint32_t> constants = {samples};
    if (sunlit) constants.push_back(*sunlit);
    return engine::createComputePipeline(context, {name + ", " + std::to_string(samples) + " samples a step", cloudShader(shader),
                                                   {workgroup.x, workgroup.y, workgroup.z}, sizeof(shared::LightSweepPush),
                                                   constants});
  };
  static_assert(shared::kMaxLightStepSamples == 2);
  return {make(1), make(2)};
}

}  // namespace

LightSweepKernel::LightSweepKernel(engine::GpuContext& context)
    : rays_(sweepPipelines(context, "light rays", "light_rays.comp", {shared::kLightRays, shared::kLightRays, 1}, 1u)),
      raysUnshadowed_(sweepPipelines(context, "light rays unshadowed", "light_rays.comp", {shared::kLightRays, shared::kLightRays, 1}, 0u)),
      perSlice_(sweepPipelines(context, "light sweep per slice", "light_sweep.comp",
                               {shared::kLightWorkgroupX, shared::kLightWorkgroupY, 1}, std::nullopt)),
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
               "light sweep full sun"),
      noCarry_(context, {sizeof(float) * 2, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT}, "light rays without a carry"),
      visibility_(context, densitySampler_.get()),
      orders_(context) {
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

// The ray kernel's workgroups a side: tiles of kLightRays - 1 of the rays below the voxels.
glm::ivec2 rayTiles(const LightSweepGeometry& g) {
  constexpr int kOwned = static_cast<int>(shared::kLightRays) - 1;
  return (g.lastRay - g.firstRay + kOwned) / kOwned;
}

// LightTarget::carry's bytes for a dispatch of `workgroups`: two floats a ray.
VkDeviceSize carryBytes(VkDeviceSize workgroups) { return workgroups * shared::kLightRays * shared::kLightRays * 2 * sizeof(float); }

}  // namespace

uint32_t LightSweepKernel::raySteps(const LightSweepParams& params) {
  return params.lightSize[LightSweepGeometry::make(params.lightSize, params.boxSize, params.sunDirection).a];
}

VkDeviceSize LightSweepKernel::rayCarryBytes(const GridSize& lightSize) {
  // A side of rays spans the slice and the drift across the slices (a step of at most a cell along b and c).
  constexpr uint32_t kOwned = shared::kLightRays - 1;
  const uint32_t edge = std::max({lightSize.x, lightSize.y, lightSize.z});
  const VkDeviceSize tiles = (2 * edge + kOwned) / kOwned;
  return carryBytes(tiles * tiles);
}

void LightSweepKernel::record(VkCommandBuffer cmd, VkImageView densityPairs, const LightTarget& target,
                              const LightSweepParams& params) const {
  const bool perSlice = params.method == LightSweepMethod::PerSlice;
  if (perSlice ? target.buffer == VK_NULL_HANDLE || target.texels == VK_NULL_HANDLE : target.image == VK_NULL_HANDLE)
    throw std::invalid_argument(perSlice ? "LightSweepKernel: the per-slice sweep writes a buffer, and none was given"
                                         : "LightSweepKernel: the rays write the light image, and none was given");
  const LightSweepGeometry g = LightSweepGeometry::make(params.lightSize, params.boxSize, params.sunDirection);
  const GridSize& size = params.lightSize;
  const uint32_t slices = size[g.a], end = std::min(params.steps.y, slices);  // rays: the range's steps [steps.x, end)
  const bool ranged = params.steps.x > 0 || end < slices;
  if (ranged && (perSlice || target.carry == VK_NULL_HANDLE))
    throw std::invalid_argument(perSlice ? "LightSweepKernel: the per-slice sweep cannot record a range of steps"
                                         : "LightSweepKernel: rays in a range of steps carry their light in a buffer, and none was given");
  shared::LightSweepPush push{};
  push.axes = {static_cast<uint32_t>(g.a), static_cast<uint32_t>(g.b), static_cast<uint32_t>(g.c), g.towardsPlus ? 1u : 0u};
  push.size = {size.x, size.y, size.z, 0u};
  push.step = {static_cast<float>(g.step.x), static_cast<float>(g.step.y), static_cast<float>(g.step.z),
               static_cast<float>(g.segment)};
  const Scattering& s = params.scattering;
  push.optics = {static_cast<float>(s.extinction), static_cast<float>(s.albedo), static_cast<float>(s.forwardFraction()),
                 params.densityBlend};
  push.orientation = glm::uvec4(params.orientation, params.steps.x, end, 0u);
  const bool shadowed = params.sunlitMap != VK_NULL_HANDLE;
  if (shadowed) sunlitRows(params, push);  // else the 1x1 map: any coordinates read 1
  if (params.stepSamples < 1 || params.stepSamples > shared::kMaxLightStepSamples)
    throw std::invalid_argument("LightSweepKernel: " + std::to_string(params.stepSamples) + " density samples a step");
  const engine::Pipeline& pipeline = (perSlice ? perSlice_ : shadowed ? rays_ : raysUnshadowed_)[params.stepSamples - 1];
  pipeline.bind(cmd);
  engine::DescriptorWriter descriptors(pipeline);
  descriptors.image(0, densityPairs, densitySampler_.get()).image(3, shadowed ? params.sunlitMap : fullSun_.view(), sunlitSampler_.get());
  if (perSlice) descriptors.buffer(1, target.buffer).texelBuffer(2, target.texels);
  else descriptors.image(1, target.image).buffer(2, ranged ? target.carry : noCarry_.get());
  descriptors.push(cmd);
  if (!perSlice) {
    if (params.steps.x >= end) return;  // no step in the range
    const glm::ivec2 tiles = rayTiles(g);
    if (carryBytes(VkDeviceSize(tiles.x) * VkDeviceSize(tiles.y)) > rayCarryBytes(size))
      throw std::logic_error("LightSweepKernel: the rays outnumber rayCarryBytes' bound");
    push.rays = {g.fixedStep.x, g.fixedStep.y, g.firstRay.x, g.firstRay.y};
    pipeline.push(cmd, push);
    pipeline.dispatch(cmd, tiles.x * shared::kLightRays, tiles.y * shared::kLightRays);
    return;
  }
  for (uint32_t k = 0; k < slices; ++k) {
    push.size.w = g.towardsPlus ? k : slices - 1 - k;
    pipeline.push(cmd, push);
    pipeline.dispatch(cmd, size[g.b], size[g.c]);
    if (k + 1 < slices) engine::computeToComputeBarrier(pipeline.context().vk(), cmd);  // the next slice reads this one through the texel view
  }
}

}  // namespace clouds
