#pragma once
// Sky background: the analytic sky and the sun disk. Drawn inside the
// terrain's render pass after the terrain (TerrainPass::Frame::sky), where
// its depth test finds nothing in front (reversed Z: depth 0), so covered
// pixels cost nothing and the HDR target is not loaded and stored twice.
#include <vulkan/vulkan.h>

#include "engine/gpu/pipeline.h"

namespace engine {

class GpuContext;

class SkyPass {
 public:
  explicit SkyPass(GpuContext& context);
  // Records the sky into the current rendering (colour kHdrFormat, depth
  // kDepthFormat with the scene's depth already written).
  void draw(VkCommandBuffer cmd, VkBuffer frameUniforms) const;

 private:
  Pipeline pipeline_;
};

}  // namespace engine
