#include "modules/clouds/render/cloud_upsample.h"

#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "modules/clouds/cloud_shaders.h"
#include "modules/clouds/render/cloud_march_pass.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

CloudUpsample::CloudUpsample(engine::GpuContext& context) : context_(context) {
  nearest_ = engine::createSampler(context, {VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                             VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                   "cloud upsample");
}

const engine::Pipeline& CloudUpsample::pipelineFor(VkFormat format, bool gathered) const {
  auto found = composite_.find({format, gathered});
  if (found == composite_.end())
    found = composite_
                .emplace(std::pair{format, gathered},
                         engine::createGraphicsPipeline(
                             context_, cloudCompositingPipeline("cloud composite",
                                                                cloudShader(gathered ? "cloud_composite_gathered.frag" : "cloud_composite.frag"),
                                                                sizeof(shared::CompositePush), format)))
                .first;
  return found->second;
}

engine::ImageHandle CloudUpsample::addComposite(engine::RenderGraph& graph, engine::ImageHandle color,
                                                engine::ImageHandle clouds, engine::ImageHandle depth, VkRect2D area,
                                                VkBuffer viewUniforms, engine::ImageHandle lowDistance) const {
  struct Data {
    engine::ImageHandle color, clouds, depth, lowDistance;
  };
  const engine::Pipeline& composite = pipelineFor(graph.imageDesc(color).format, lowDistance.valid());  // created before recording
  const VkExtent3D low = graph.imageDesc(clouds).extent;
  const shared::CompositePush push{glm::vec4(static_cast<float>(low.width), static_cast<float>(low.height),
                                             texelSizeOf({low.width, low.height}))};
  return graph.addPass<Data>(
      "cloud composite",
      [&](engine::PassBuilder& b, Data& d) {
        d.clouds = b.read(clouds, engine::Access::FragmentSampled);
        d.depth = b.read(depth, engine::Access::FragmentSampled);
        if (lowDistance.valid()) d.lowDistance = b.read(lowDistance, engine::Access::FragmentSampled);
        d.color = b.colorAttachment(color, engine::LoadOp::Load);
      },
      [this, &composite, viewUniforms, push, area](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        if (area.extent.width == 0 || area.extent.height == 0) return;
        context_.vk().CmdSetScissor(cmd, 0, 1, &area);  // outside every cloud's box the composite would change nothing
        composite.bind(cmd);
        engine::DescriptorWriter writer(composite);
        writer.buffer(0, viewUniforms).image(1, r.view(d.clouds), nearest_.get()).image(2, r.view(d.depth), nearest_.get());
        if (d.lowDistance.valid()) writer.image(3, r.view(d.lowDistance), nearest_.get());
        writer.push(cmd);
        composite.push(cmd, push);
        context_.vk().CmdDraw(cmd, 3, 1, 0, 0);
      }).color;
}

}  // namespace clouds
