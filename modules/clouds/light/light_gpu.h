#pragma once
// The light volume on the GPU: a plain recorder given explicit resources
// (like CaStepKernel), all inside one record() call: by rays in one dispatch
// (the default), or one dispatch per slice along the sun's dominant axis with
// a barrier between slices (the baseline; light_volume.h has both). The
// light entering the box is 1, or what a sun-space map of the clouds between
// the box and the sun lets through (inter-cloud shadows).
#include <array>

#include <vulkan/vulkan.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/device_handle.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "modules/clouds/light/light_orders.h"
#include "modules/clouds/light/light_visibility.h"
#include "modules/clouds/light/light_volume.h"
#include "shared/cloud_render_interface.h"

namespace engine {
class GpuContext;
}

namespace clouds {

struct LightSweepParams {
  GridSize lightSize;
  glm::dvec3 boxSize{1.0};
  glm::dvec3 sunDirection{0.0, 1.0, 0.0};
  Scattering scattering;
  float densityBlend = 1.0f;  // where between the density pair's two states
  // The light arriving from outside the box: a sun-space map (sampled
  // linearly, in SHADER_READ_ONLY_OPTIMAL) and the box in its frame; none: 1.
  VkImageView sunlitMap = VK_NULL_HANDLE;
  glm::dvec3 boxMin{0.0};
  glm::dmat4 worldToMap{1.0};  // world (x, y, z, 1) to the map's (u, v, 0, 1)
  // The density turned or mirrored in the box (cloud_orientation.h); `lightSize` is along the world's axes.
  uint32_t orientation = 0;
  LightSweepMethod method = LightSweepMethod::Rays;
  // Rays only: the sweep steps [x, y) recorded (raySteps has how many there are; the default: all): an update
  // spread over frames records a range a frame, the rays' light carried from one to the next in LightTarget::carry.
  glm::uvec2 steps{0u, ~0u};
  // The density samples a step takes along its segment (lightStepSamples of the density and light grids; 1 to
  // kMaxLightStepSamples).
  uint32_t stepSamples = 1;
};

// The light image's format: x the light with the sunlit map, y the cloud's own
// share (with 1 entering the box); the escape model's z the visibility
// (light_visibility.h) and w log2 of x, both written by its visibility pass.
inline constexpr VkFormat kLightFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

// Where a sweep writes the two lights of every cell (x, y of kLightFormat; z and w are 0).
struct LightTarget {
  // Rays: the light image itself (kLightFormat, lightSize, STORAGE usage, in GENERAL).
  VkImageView image = VK_NULL_HANDLE;
  // Per slice: lightSize texels of four floats, x fastest, and a kLightFormat
  // view of them (UNIFORM_TEXEL_BUFFER usage) that each slice reads the
  // previous one through, so the caller declares the pass's access to the
  // buffer as a sampled read and a storage write, and copies it into the image.
  VkBuffer buffer = VK_NULL_HANDLE;
  VkBufferView texels = VK_NULL_HANDLE;
  // Rays in ranges of steps (LightSweepParams::steps): each ray's light from one range to the next, a storage
  // buffer of LightSweepKernel::rayCarryBytes that the pass declares as read and written. None: whole sweeps only.
  VkBuffer carry = VK_NULL_HANDLE;
};

class LightSweepKernel {
 public:
  explicit LightSweepKernel(engine::GpuContext& context);
  // `densityPairs`: the pair image in SHADER_READ_ONLY_OPTIMAL (sampled linearly,
  // transparent black beyond the grid). Throws std::invalid_argument when
  // `target` lacks what params.method writes.
  void record(VkCommandBuffer cmd, VkImageView densityPairs, const LightTarget& target, const LightSweepParams& params) const;
  // The escape model's third channel, recorded after the sweep.
  const LightVisibilityKernel& visibility() const { return visibility_; }
  // The orders model's scattering orders, recorded after the visibility.
  const LightOrdersKernel& orders() const { return orders_; }
  // The steps a sweep of `params` by rays has (LightSweepParams::steps), one a slice.
  static uint32_t raySteps(const LightSweepParams& params);
  // The bytes of LightTarget::carry for a light grid, whatever the sun.
  static VkDeviceSize rayCarryBytes(const GridSize& lightSize);

 private:
  // Rays with a sunlit map, and without, and the per-slice sweep; each by a step's density samples less one.
  std::array<engine::Pipeline, shared::kMaxLightStepSamples> rays_, raysUnshadowed_, perSlice_;
  engine::DeviceHandle<VkSampler> densitySampler_;
  engine::DeviceHandle<VkSampler> sunlitSampler_;
  engine::Image fullSun_;  // 1x1 of 1: the map of a cloud nothing shadows
  engine::Buffer noCarry_;  // bound for whole sweeps, which never read or write it
  LightVisibilityKernel visibility_;
  LightOrdersKernel orders_;
};

}  // namespace clouds
