#pragma once
// Half-resolution cloud rendering: the edge-aware composite of the half-size
// cloud image over the full-size HDR image, limited to where clouds are.
#include "engine/gpu/device_handle.h"
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"

namespace clouds {

class CloudUpsample {
 public:
  explicit CloudUpsample(engine::GpuContext& context);

  // Blends `clouds` (half resolution: radiance, transmittance) over `hdr`
  // inside `area` (full-resolution pixels), reading the scene's depth.
  engine::ImageHandle addComposite(engine::RenderGraph& graph, engine::ImageHandle hdr, engine::ImageHandle clouds,
                                   engine::ImageHandle depth, VkRect2D area, VkBuffer frameUniforms) const;

 private:
  engine::Pipeline composite_;
  engine::DeviceHandle<VkSampler> nearest_;
};

}  // namespace clouds
