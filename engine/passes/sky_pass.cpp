#include "engine/passes/sky_pass.h"

#include "engine/gpu/descriptors.h"
#include "engine/passes/engine_shaders.h"

namespace engine {

SkyPass::SkyPass(GpuContext& context) {
  GraphicsPipelineDesc desc;
  desc.name = "sky";
  desc.vertexSpirv = engineShader("fullscreen.vert");
  desc.fragmentSpirv = engineShader("sky.frag");
  desc.colorFormats = {kHdrFormat};
  desc.depthFormat = kDepthFormat;
  desc.depthTest = true;
  desc.depthCompare = VK_COMPARE_OP_EQUAL;  // the triangle is at depth 0: only where nothing was drawn
  pipeline_ = createGraphicsPipeline(context, desc);
}

ImageHandle SkyPass::add(RenderGraph& graph, ImageHandle hdr, ImageHandle depth, VkBuffer frameUniforms) const {
  struct Data {
    ImageHandle hdr;
  };
  return graph.addPass<Data>(
      "sky",
      [&](PassBuilder& b, Data& d) {
        b.depthTest(depth);
        d.hdr = b.colorAttachment(hdr, LoadOp::Load);
      },
      [this, frameUniforms](const PassResources&, const Data&, VkCommandBuffer cmd) {
        pipeline_.bind(cmd);
        DescriptorWriter(pipeline_).buffer(0, frameUniforms).push(cmd);
        vkCmdDraw(cmd, 3, 1, 0, 0);
      }).hdr;
}

}  // namespace engine
