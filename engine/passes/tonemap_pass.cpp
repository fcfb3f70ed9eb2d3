#include "engine/passes/tonemap_pass.h"

#include <stdexcept>
#include <string>

#include "engine/gpu/core_shaders.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "engine/passes/engine_shaders.h"
#include "shared/engine_interface.h"

namespace engine {

bool isSrgbFormat(VkFormat format) {
  return format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_A8B8G8R8_SRGB_PACK32;
}

TonemapPass::TonemapPass(GpuContext& context, VkFormat outputFormat) : encodeInShader_(!isSrgbFormat(outputFormat)) {
  GraphicsPipelineDesc desc;
  desc.name = "tonemap";
  desc.vertexSpirv = coreShader("fullscreen.vert");
  desc.fragmentSpirv = engineShader("tonemap.frag");
  desc.pushConstantSize = sizeof(shared::TonemapPush);
  desc.colorFormats = {outputFormat};
  pipeline_ = createGraphicsPipeline(context, desc);
  sampler_ = createSampler(context, {VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST}, "tonemap");
}

ImageHandle TonemapPass::add(RenderGraph& graph, ImageHandle hdr, ImageHandle output,
                             const TonemapSettings& settings) const {
  struct Data {
    ImageHandle hdr, output;
  };
  // Dithering is only meaningful where the shader writes encoded 8-bit values.
  const float dither = settings.dither && encodeInShader_ ? 1.0f / 255.0f : 0.0f;
  const shared::TonemapPush push{glm::vec4(settings.exposure, encodeInShader_ ? 1.0f : 0.0f, dither, 0.0f)};
  const VkExtent3D in = graph.imageDesc(hdr).extent, out = graph.imageDesc(output).extent;
  if (in.width != out.width || in.height != out.height)  // the shader reads the HDR pixel under each output pixel
    throw std::logic_error("tonemap: the HDR image is " + std::to_string(in.width) + "x" + std::to_string(in.height) +
                           " but the output " + std::to_string(out.width) + "x" + std::to_string(out.height));
  return graph.addPass<Data>(
      "tonemap",
      [&](PassBuilder& b, Data& d) {
        d.hdr = b.read(hdr, Access::FragmentSampled);
        d.output = b.colorAttachment(output, LoadOp::DontCare);
      },
      [this, push](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
        pipeline_.bind(cmd);
        DescriptorWriter(pipeline_).image(0, r.view(d.hdr), sampler_.get()).push(cmd);
        pipeline_.push(cmd, push);
        vkCmdDraw(cmd, 3, 1, 0, 0);
      }).output;
}

}  // namespace engine
