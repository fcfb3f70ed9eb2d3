#pragma once
// The clouds' shadow on the ground: a sun-space map (orthographic along the
// sun, centred under the camera, snapped to whole texels so it does not
// shimmer as the camera moves) of the share of the sun's light that passes
// every cloud, for the host's ground lighting. Each cloud with a light volume
// draws its box's footprint (cloud_shadow.frag.glsl); its light volume
// already holds what its forward-scattering model lets through (its own
// share, without the shadow of other clouds: the product counts each once),
// so no ray is marched. A receiver is taken to be below the clouds (terrain under a cloud
// layer): a point inside or above a box is shaded as if under it.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device_handle.h"
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/render/tiny_cloud_march.h"

namespace engine {
class GpuContext;
}

namespace clouds {

struct ShadowMapFrame {
  glm::dmat4 worldToMap{1.0};  // world (x, y, z, 1) to (u, v, 0, 1), u and v in [0, 1] across the map
  glm::dvec3 origin{0.0};      // the world point at the map's centre
  glm::dvec3 axisU{0.0}, axisV{0.0};  // world vectors across the whole map
  uint32_t texels = 0;         // a side
};

// Unit axes across the sun (unit, towards it), the map's u and v.
std::pair<glm::dvec3, glm::dvec3> sunPlaneAxes(const glm::dvec3& sun);

// The map of `metres` a side and `texels` a side around `camera` for a sun along `sun` (unit, towards it).
ShadowMapFrame shadowMapFrame(const glm::dvec3& camera, const glm::dvec3& sun, double metres, uint32_t texels);

struct ShadowCaster {
  engine::ImageHandle light;  // the cloud's light volume
  glm::dvec3 boxMin{0.0}, boxSize{0.0};
  std::optional<glm::uvec4> tinySlot;  // where the tiny clouds' atlas holds this frame's copy of its light (CloudFrame's)
};

class CloudShadowPass {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R16_SFLOAT;

  explicit CloudShadowPass(engine::GpuContext& context);
  // A pass `name` that clears `map` to 1 (full sun) and multiplies in every caster's own share. With `tiny`, the
  // casters the atlas holds are one draw (the map multiplies: their order does not matter).
  engine::ImageHandle add(engine::RenderGraph& graph, std::string name, engine::ImageHandle map,
                          const std::vector<ShadowCaster>& casters, const ShadowMapFrame& frame, const glm::dvec3& sun,
                          const TinyShadowInputs* tiny = nullptr) const;

 private:
  engine::GpuContext& context_;
  engine::Pipeline pipeline_, tinyPipeline_;
  engine::DeviceHandle<VkSampler> lightSampler_;
};

}  // namespace clouds
