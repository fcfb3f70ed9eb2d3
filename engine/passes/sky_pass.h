#pragma once
// Sky background: the analytic sky and the sun disk, drawn after the
// terrain where its depth test finds nothing in front (reversed Z: depth 0),
// so covered pixels cost nothing.
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"
#include "engine/passes/frame_formats.h"

namespace engine {

class SkyPass {
 public:
  explicit SkyPass(GpuContext& context);
  // Draws into `hdr` where `depth` is still clear; returns the new `hdr`.
  ImageHandle add(RenderGraph& graph, ImageHandle hdr, ImageHandle depth, VkBuffer frameUniforms) const;

 private:
  Pipeline pipeline_;
};

}  // namespace engine
