#pragma once
// Terrain: forward Lambert shading from the sun plus sky ambient and aerial
// perspective, over the sky, with a reversed-Z depth buffer.
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"

namespace engine {

class GpuMesh;

class TerrainPass {
 public:
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  struct Output {
    ImageHandle color;
    ImageHandle depth;  // reversed Z: 0 where nothing was drawn
  };

  explicit TerrainPass(GpuContext& context);
  // `mesh` may be null (no terrain): the depth is then only cleared.
  Output add(RenderGraph& graph, ImageHandle hdr, const GpuMesh* mesh, VkBuffer frameUniforms) const;

 private:
  Pipeline pipeline_;
};

}  // namespace engine
