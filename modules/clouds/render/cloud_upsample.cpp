#include "modules/clouds/render/cloud_upsample.h"

#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "engine/passes/engine_shaders.h"
#include "modules/clouds/cloud_shaders.h"
#include "modules/clouds/render/cloud_march_pass.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

CloudUpsample::CloudUpsample(engine::GpuContext& context) {
  engine::GraphicsPipelineDesc down;
  down.name = "cloud depth downsample";
  down.vertexSpirv = engine::engineShader("fullscreen.vert");
  down.fragmentSpirv = cloudShader("depth_downsample.frag");
  down.colorFormats = {kDistanceFormat};
  downsample_ = engine::createGraphicsPipeline(context, down);

  engine::GraphicsPipelineDesc up;
  up.name = "cloud composite";
  up.vertexSpirv = engine::engineShader("fullscreen.vert");
  up.fragmentSpirv = cloudShader("cloud_composite.frag");
  up.pushConstantSize = sizeof(shared::CompositePush);
  up.colorFormats = {CloudMarchPass::kTargetFormat};
  up.blend = engine::BlendMode::AddScaledByTransmittance;
  composite_ = engine::createGraphicsPipeline(context, up);
  nearest_ = engine::createSampler(context, {VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                             VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                   "cloud upsample");
}

engine::ImageHandle CloudUpsample::addDepthDownsample(engine::RenderGraph& graph, engine::ImageHandle depth,
                                                      VkExtent2D lowSize, VkBuffer frameUniforms) const {
  struct Data {
    engine::ImageHandle depth, distance;
  };
  return graph.addPass<Data>(
      "cloud depth downsample",
      [&](engine::PassBuilder& b, Data& d) {
        d.depth = b.read(depth, engine::Access::FragmentSampled);
        d.distance = b.colorAttachment(
            b.createImage("cloud distance", engine::ImageDesc::image2D(lowSize.width, lowSize.height, kDistanceFormat)),
            engine::LoadOp::DontCare);
      },
      [this, frameUniforms](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        downsample_.bind(cmd);
        engine::DescriptorWriter(downsample_).buffer(0, frameUniforms).image(1, r.view(d.depth), nearest_.get()).push(cmd);
        vkCmdDraw(cmd, 3, 1, 0, 0);
      }).distance;
}

engine::ImageHandle CloudUpsample::addComposite(engine::RenderGraph& graph, engine::ImageHandle hdr,
                                                engine::ImageHandle clouds, engine::ImageHandle lowDistance,
                                                engine::ImageHandle depth, VkBuffer frameUniforms) const {
  struct Data {
    engine::ImageHandle hdr, clouds, distance, depth;
  };
  const VkExtent3D low = graph.imageDesc(clouds).extent;
  const shared::CompositePush push{glm::vec4(static_cast<float>(low.width), static_cast<float>(low.height),
                                             1.0f / static_cast<float>(low.width), 1.0f / static_cast<float>(low.height))};
  return graph.addPass<Data>(
      "cloud composite",
      [&](engine::PassBuilder& b, Data& d) {
        d.clouds = b.read(clouds, engine::Access::FragmentSampled);
        d.distance = b.read(lowDistance, engine::Access::FragmentSampled);
        d.depth = b.read(depth, engine::Access::FragmentSampled);
        d.hdr = b.colorAttachment(hdr, engine::LoadOp::Load);
      },
      [this, frameUniforms, push](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        composite_.bind(cmd);
        engine::DescriptorWriter(composite_)
            .buffer(0, frameUniforms)
            .image(1, r.view(d.clouds), nearest_.get())
            .image(2, r.view(d.distance), nearest_.get())
            .image(3, r.view(d.depth), nearest_.get())
            .push(cmd);
        composite_.push(cmd, push);
        vkCmdDraw(cmd, 3, 1, 0, 0);
      }).hdr;
}

}  // namespace clouds
