#pragma once
// Half-resolution cloud rendering: the scene's distance at half resolution
// (for the march to stop at), and the edge-aware composite of the half-size
// cloud image over the full-size HDR image.
#include "engine/gpu/device_handle.h"
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"

namespace clouds {

class CloudUpsample {
 public:
  static constexpr VkFormat kDistanceFormat = VK_FORMAT_R32_SFLOAT;

  explicit CloudUpsample(engine::GpuContext& context);

  // A new half-resolution image of scene distances (metres, +inf for sky).
  engine::ImageHandle addDepthDownsample(engine::RenderGraph& graph, engine::ImageHandle depth, VkExtent2D lowSize,
                                         VkBuffer frameUniforms) const;
  // Blends `clouds` (half resolution: radiance, transmittance) over `hdr`.
  engine::ImageHandle addComposite(engine::RenderGraph& graph, engine::ImageHandle hdr, engine::ImageHandle clouds,
                                   engine::ImageHandle lowDistance, engine::ImageHandle depth, VkBuffer frameUniforms) const;

 private:
  engine::Pipeline downsample_;
  engine::Pipeline composite_;
  engine::DeviceHandle<VkSampler> nearest_;
};

}  // namespace clouds
