#pragma once
// Terrain: forward Lambert shading from the sun plus sky ambient and aerial
// perspective, with a reversed-Z depth buffer. The first pass of a frame: it
// creates the HDR target (the sky pass then fills what it left clear).
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"
#include "engine/passes/frame_formats.h"
#include "shared/engine_interface.h"

namespace engine {

class GpuMesh;

class TerrainPass {
 public:
  struct Output {
    ImageHandle color;
    ImageHandle depth;  // reversed Z: 0 where nothing was drawn
  };

  explicit TerrainPass(GpuContext& context);
  // `mesh` may be null (no terrain): colour and depth are then only cleared.
  // Primitives outside the view of `frame` are not drawn, levels of detail
  // are chosen with `detail` (ViewPoint::detail), the rest drawn nearest first.
  // `frameUniforms` holds `frame` on the GPU.
  Output add(RenderGraph& graph, VkExtent2D extent, const GpuMesh* mesh, VkBuffer frameUniforms,
             const shared::FrameUniforms& frame, float detail = 1.0f) const;

 private:
  Pipeline pipeline_;            // back faces culled
  Pipeline doubleSidedPipeline_;  // for glTF doubleSided materials
};

}  // namespace engine
