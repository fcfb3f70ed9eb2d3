#pragma once
// The clouds pass: each cloud's box ray marched in a full-screen draw limited
// by a scissor to the box's projection, far to near, blended over the target;
// clouds whose boxes interpenetrate marched together (cloud_clusters.h).
#include <map>
#include <span>
#include <string>
#include <vector>

#include "engine/gpu/device_handle.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/pipeline_variants.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/render/cloud_cluster_march.h"
#include "modules/clouds/render/cloud_instance.h"
#include "modules/clouds/render/cloud_view.h"
#include "modules/clouds/render/tiny_cloud_march.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

struct MarchTarget {
  engine::ImageHandle color;  // the host's colour image, or a half-resolution or sparse cloud target
  engine::LoadOp load = engine::LoadOp::Load;
  engine::ImageHandle depth;  // the host's full-resolution depth (CloudView::depth says its convention)
  // The resolution the march's rays are spaced for: the target's, or, for a
  // sparse target (view.marchPixels), the resolution its pixels are picked from.
  VkExtent2D resolution{0, 0};  // 0: the target's size
};

// What the march draws: the colour, and the clouds' depth beside it
// (kCloudDepthFormat, shared::kCloudDepthUnit: temporal reprojection's).
struct MarchImages {
  engine::ImageHandle color, cloudDepth;
};
inline constexpr VkFormat kCloudDepthFormat = VK_FORMAT_R16_SFLOAT;

// A full-screen pass that draws premultiplied cloud radiance and
// transmittance onto a `format` image (dst = src.rgb + src.a * dst): the
// march (with the clouds' depth as a second attachment, blended alike) and
// the half-resolution composite.
engine::GraphicsPipelineDesc cloudCompositingPipeline(std::string name, std::span<const uint32_t> fragmentSpirv,
                                                      uint32_t pushConstantSize, VkFormat format, bool withCloudDepth = false);

class CloudMarchPass {
 public:
  // The half-resolution target's format (and the format tests read back).
  static constexpr VkFormat kLowTargetFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

  explicit CloudMarchPass(engine::GpuContext& context);

  // With `clusters`, interpenetrating clouds are marched together (as many
  // clusters as it has room for); without, every cloud alone, far to near.
  // With `tiny`, runs of clouds whose copy the atlas holds (CloudFrame::tinySlot) are one draw each.
  MarchImages add(engine::RenderGraph& graph, const MarchTarget& target, const std::vector<CloudFrame>& clouds,
                  const CloudQuality& quality, VkBuffer viewUniforms, const CloudView& view, ClusterBlocks* clusters = nullptr,
                  const TinyCloudInputs* tiny = nullptr) const;

 private:
  // The pipeline for a target format, an octave count and whether a = 1/2
  // (specialization constants of the march): scenes use one or two.
  const engine::Pipeline& pipelineFor(VkFormat format, const MultipleScattering& multiple) const;

  engine::GpuContext& context_;
  mutable std::map<VkFormat, engine::PipelineVariants<engine::GraphicsPipelineDesc>> pipelines_;  // a cache, per format
  ClusterMarch clusterMarch_;
  TinyCloudMarch tinyMarch_;
  engine::DeviceHandle<VkSampler> densitySampler_;  // linear, transparent-black border
  engine::DeviceHandle<VkSampler> clampSampler_;    // linear, clamp to edge (light)
  engine::DeviceHandle<VkSampler> depthSampler_;    // nearest
};

// 1 / the size of an image of `extent`: the texel size the composite and the resolve address low texels' centres
// by (the same floats, so the resolve's scene distances are read at the very texels the composite weighs).
inline glm::vec2 texelSizeOf(VkExtent2D extent) {
  return {1.0f / static_cast<float>(extent.width), 1.0f / static_cast<float>(extent.height)};
}

// The pixel rectangle a box covers on screen (the whole screen when the box
// reaches behind the camera).
VkRect2D projectedRect(const glm::mat4& viewProjection, const glm::dvec3& boxMin, const glm::dvec3& boxSize, VkExtent2D extent);
// The union of the clouds' rectangles.
VkRect2D coveredRect(const std::vector<CloudFrame>& clouds, const glm::mat4& viewProjection, VkExtent2D extent);
// The pixels of a `full` image that an upsample from `low` (each output
// pixel reads the four low texels around it) can change when only the texels
// in `lowRect` hold something.
VkRect2D upsampledRect(VkRect2D lowRect, VkExtent2D low, VkExtent2D full);

}  // namespace clouds
