#include "modules/clouds/render/clouds_renderer.h"

#include <algorithm>

namespace clouds {

engine::ImageHandle CloudsRenderer::add(engine::RenderGraph& graph, engine::ImageHandle color, engine::ImageHandle depth,
                                        const std::vector<CloudFrame>& frames, const CloudFrameInputs& inputs) const {
  if (frames.empty()) return color;
  if (inputs.quality.renderScale >= 1.0)
    return march_.add(graph, {color, engine::LoadOp::Load, depth}, frames, inputs.quality, inputs.viewUniforms, inputs.view, inputs.clusters);

  const VkExtent3D full = graph.imageDesc(color).extent;
  const VkExtent2D low{std::max(1u, (full.width + 1) / 2), std::max(1u, (full.height + 1) / 2)};
  // A fresh half-resolution target the march clears to "no cloud" (transmittance 1).
  const engine::ImageHandle target = graph.createImage(
      "cloud target", engine::ImageDesc::image2D(low.width, low.height, CloudMarchPass::kLowTargetFormat));
  const engine::ImageHandle lowClouds =
      march_.add(graph, {target, engine::LoadOp::Clear, depth}, frames, inputs.quality, inputs.viewUniforms, inputs.view, inputs.clusters);
  // Where the march drew (its scissors), grown by the upsample's reach.
  const VkRect2D area = upsampledRect(coveredRect(frames, inputs.view.viewProjection(), low), low, {full.width, full.height});
  return upsample_.addComposite(graph, color, lowClouds, depth, area, inputs.viewUniforms);
}

}  // namespace clouds
