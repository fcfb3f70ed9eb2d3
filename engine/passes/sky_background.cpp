#include "engine/passes/sky_background.h"

#include "engine/gpu/descriptors.h"
#include "engine/passes/engine_shaders.h"
#include "engine/passes/frame_formats.h"

namespace engine {

SkyBackground::SkyBackground(GpuContext& context) {
  GraphicsPipelineDesc desc;
  desc.name = "sky";
  desc.vertexSpirv = engineShader("sky.vert");
  desc.fragmentSpirv = engineShader("sky.frag");
  desc.colorFormats = {kHdrFormat};
  desc.depthFormat = kDepthFormat;
  desc.depthTest = true;
  desc.depthCompare = VK_COMPARE_OP_EQUAL;  // the triangle is at depth 0: only where nothing was drawn
  pipeline_ = createGraphicsPipeline(context, desc);
}

void SkyBackground::draw(VkCommandBuffer cmd, VkBuffer frameUniforms) const {
  pipeline_.bind(cmd);
  DescriptorWriter(pipeline_).buffer(0, frameUniforms).push(cmd);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace engine
