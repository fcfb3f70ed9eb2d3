#pragma once
// Temporal reprojection of the clouds (quality.temporal = n^2: 4 or 16): each
// frame the march takes one pixel of each n x n block of the march
// resolution, in a Bayer order, into a target n times smaller on each axis;
// the resolve (cloud_resolve.frag.glsl) reprojects the last frame's image for
// the rest, with the clouds' depth the march wrote, and keeps the result as
// the next frame's history. One view a Context: a second view would read the
// first one's history.
#include <array>
#include <map>
#include <memory>

#include "engine/gpu/device_handle.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/render/cloud_march_pass.h"

namespace clouds {

// A resolve's outputs: the resolved clouds (the next frame's history) and, when it drew onto the scene, the scene's
// colour; otherwise each pixel's scene distance for the composite (kSceneDistanceFormat, metres, +inf where the host
// drew nothing: CloudUpsample::addComposite's `lowDistance`).
struct ResolvedClouds {
  engine::ImageHandle clouds, scene, sceneDistance;
};
inline constexpr VkFormat kSceneDistanceFormat = VK_FORMAT_R32_SFLOAT;

class CloudTemporal {
 public:
  explicit CloudTemporal(engine::GpuContext& context);

  // The block edge n of a temporal setting (1: every pixel every frame).
  static uint32_t blockEdge(unsigned temporal);
  // The setting this frame marches with: `temporal`, or 1 (every pixel) while there is no history for a march
  // at `resolution` (the first frame, a resize), so a first frame is as sharp as without reprojection.
  unsigned thisFrame(unsigned temporal, VkExtent2D resolution) const;
  // This frame's CloudViewUniforms::marchPixels for thisFrame's setting: which pixel of each block the march takes.
  glm::vec4 marchPixels(unsigned temporal) const;
  // The march target's size for a march resolution.
  static VkExtent2D sparseSize(VkExtent2D resolution, unsigned temporal);

  // The resolved clouds at `resolution` (also the next frame's history): the sparse march's images
  // (marched with marchPixels(temporal), temporal from thisFrame) and the last frame's. Only `area` is
  // resolved; elsewhere no cloud. With a `scene` colour image of `resolution` the resolved clouds are also
  // blended onto it in the same pass (a march at full resolution needs no composite after); without, the scene
  // distances of the host's `depth` are written at `resolution` for the composite.
  ResolvedClouds resolve(engine::RenderGraph& graph, const MarchImages& sparse, VkExtent2D resolution, VkRect2D area,
                         unsigned temporal, VkBuffer viewUniforms, const CloudView& view, engine::ImageHandle depth,
                         engine::ImageHandle scene = {});
  // A frame with no history to go on from (no cloud was drawn): the next marches every pixel.
  void forget() { hasHistory_ = false; }
  // The history a resize or a new setting replaced, which frames in flight may still read: for the caller to
  // release once they finished (null when none).
  std::shared_ptr<void> takeReplaced() { return std::move(replaced_); }

 private:
  const engine::Pipeline& ontoScene(VkFormat format) const;  // the resolve onto a scene colour of `format`

  engine::GpuContext& context_;
  engine::Pipeline pipeline_;
  mutable std::map<VkFormat, engine::Pipeline> ontoScene_;  // a cache, per scene format
  engine::DeviceHandle<VkSampler> nearest_, linear_;
  struct History {
    std::array<engine::Image, 2> images;  // this frame's and the last one's, by parity
    std::array<engine::ResourceState, 2> tracking;
  };
  std::shared_ptr<History> history_;
  bool holds(VkExtent2D resolution) const;  // a history of this size exists
  std::shared_ptr<void> replaced_;
  bool hasHistory_ = false;
  glm::mat4 previousViewProjection_{1.0f};
  glm::dvec3 previousSun_{0.0};
  uint64_t frames_ = 0;
};

}  // namespace clouds
