#pragma once
// Half-resolution cloud rendering: the edge-aware composite of the half-size
// cloud image over the host's full-size colour image, limited to where clouds are.
#include <map>

#include "engine/gpu/device_handle.h"
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"

namespace clouds {

class CloudUpsample {
 public:
  explicit CloudUpsample(engine::GpuContext& context);

  // Blends `clouds` (half resolution: radiance, transmittance) over `color`
  // inside `area` (full-resolution pixels), reading the host's depth; with `lowDistance` (the scene distance
  // at each of the clouds' texels, ResolvedClouds::sceneDistance) the texels' distances are gathered from it.
  engine::ImageHandle addComposite(engine::RenderGraph& graph, engine::ImageHandle color, engine::ImageHandle clouds,
                                   engine::ImageHandle depth, VkRect2D area, VkBuffer viewUniforms,
                                   engine::ImageHandle lowDistance = {}) const;

 private:
  const engine::Pipeline& pipelineFor(VkFormat format, bool gathered) const;

  engine::GpuContext& context_;
  mutable std::map<std::pair<VkFormat, bool>, engine::Pipeline> composite_;  // a cache, per target format and variant
  engine::DeviceHandle<VkSampler> nearest_;
};

}  // namespace clouds
