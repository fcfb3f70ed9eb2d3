#pragma once
// Sky background: fills a new HDR colour target with the analytic sky and
// the sun disk. The first pass of a frame; later passes draw over it.
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"

namespace engine {

class SkyPass {
 public:
  static constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

  explicit SkyPass(GpuContext& context);
  // Returns the HDR target, sized `extent`.
  ImageHandle add(RenderGraph& graph, VkExtent2D extent, VkBuffer frameUniforms) const;

 private:
  Pipeline pipeline_;
};

}  // namespace engine
