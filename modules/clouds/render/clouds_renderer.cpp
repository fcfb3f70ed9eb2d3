#include "modules/clouds/render/clouds_renderer.h"

#include <cmath>

namespace clouds {

engine::ImageHandle CloudsRenderer::add(engine::RenderGraph& graph, engine::ImageHandle hdr, engine::ImageHandle depth,
                                        const std::vector<CloudInstance*>& clouds, const CloudFrameInputs& inputs) const {
  if (clouds.empty()) return hdr;
  const glm::dvec3 sun(inputs.frame.sunDirection);
  std::vector<CloudFrame> frames;
  for (CloudInstance* cloud : clouds) frames.push_back(cloud->addPasses(graph, inputs.seconds, sun));

  if (inputs.quality.renderScale >= 1.0)
    return march_.add(graph, {hdr, engine::LoadOp::Load, depth}, frames, inputs.quality, inputs.frameUniforms,
                      inputs.frame, inputs.frameIndex);

  const VkExtent3D full = graph.imageDesc(hdr).extent;
  const VkExtent2D low{std::max(1u, (full.width + 1) / 2), std::max(1u, (full.height + 1) / 2)};
  // A fresh half-resolution target the march clears to "no cloud" (transmittance 1).
  const engine::ImageHandle target =
      graph.createImage("cloud target", engine::ImageDesc::image2D(low.width, low.height, CloudMarchPass::kTargetFormat));
  const engine::ImageHandle lowClouds = march_.add(graph, {target, engine::LoadOp::Clear, depth}, frames,
                                                   inputs.quality, inputs.frameUniforms, inputs.frame, inputs.frameIndex);
  // Where the march drew (its scissors), grown by the upsample's reach.
  const VkRect2D area = upsampledRect(coveredRect(frames, inputs.frame, low), low, {full.width, full.height});
  return upsample_.addComposite(graph, hdr, lowClouds, depth, area,
                                inputs.frameUniforms);
}

}  // namespace clouds
