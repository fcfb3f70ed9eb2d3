#pragma once
// The sky background: the analytic sky and the sun disk, not a pass of its
// own but a draw inside the terrain's (TerrainPass::Frame::sky), where
// its depth test finds nothing in front (reversed Z: depth 0), so covered
// pixels cost nothing and the HDR target is not loaded and stored twice.
#include <vulkan/vulkan.h>

#include "engine/gpu/pipeline.h"

namespace engine {

class GpuContext;

class SkyBackground {
 public:
  explicit SkyBackground(GpuContext& context);
  // Records the sky into the current rendering (colour kHdrFormat, depth
  // kDepthFormat with the scene's depth already written).
  void draw(VkCommandBuffer cmd, VkBuffer frameUniforms) const;

 private:
  Pipeline pipeline_;
};

}  // namespace engine
