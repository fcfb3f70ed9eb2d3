#include "modules/clouds/render/clouds_renderer.h"

#include <algorithm>

namespace clouds {

engine::ImageHandle CloudsRenderer::add(engine::RenderGraph& graph, engine::ImageHandle color, engine::ImageHandle depth,
                                        const std::vector<CloudFrame>& frames, const CloudFrameInputs& inputs) const {
  const bool reprojected = inputs.temporal != nullptr && inputs.quality.temporal > 1;
  // A frame that leaves no history (no cloud drawn, or every pixel marched) makes the next reprojected one start afresh.
  if (inputs.temporal != nullptr && (frames.empty() || !reprojected)) inputs.temporal->forget();
  if (frames.empty()) return color;
  if (reprojected) return addTemporal(graph, color, depth, frames, inputs);
  if (inputs.quality.renderScale >= 1.0)
    return march_.add(graph, {color, engine::LoadOp::Load, depth}, frames, inputs.quality, inputs.viewUniforms, inputs.view, inputs.clusters, inputs.tiny)
        .color;

  const VkExtent3D full = graph.imageDesc(color).extent;
  const VkExtent2D low = marchResolution({full.width, full.height}, inputs.quality);
  // A fresh half-resolution target the march clears to "no cloud" (transmittance 1).
  const engine::ImageHandle target = graph.createImage(
      "cloud target", engine::ImageDesc::image2D(low.width, low.height, CloudMarchPass::kLowTargetFormat));
  const engine::ImageHandle lowClouds =
      march_.add(graph, {target, engine::LoadOp::Clear, depth}, frames, inputs.quality, inputs.viewUniforms, inputs.view, inputs.clusters, inputs.tiny)
          .color;
  // Where the march drew (its scissors), grown by the upsample's reach.
  const VkRect2D area = upsampledRect(coveredRect(frames, inputs.view.viewProjection(), low), low, {full.width, full.height});
  return upsample_.addComposite(graph, color, lowClouds, depth, area, inputs.viewUniforms);
}

VkExtent2D CloudsRenderer::marchResolution(VkExtent2D full, const CloudQuality& quality) {
  if (quality.renderScale >= 1.0) return full;
  return {std::max(1u, (full.width + 1) / 2), std::max(1u, (full.height + 1) / 2)};
}

engine::ImageHandle CloudsRenderer::addTemporal(engine::RenderGraph& graph, engine::ImageHandle color, engine::ImageHandle depth,
                                                const std::vector<CloudFrame>& frames, const CloudFrameInputs& inputs) const {
  const VkExtent3D full = graph.imageDesc(color).extent;
  const VkExtent2D resolution = marchResolution({full.width, full.height}, inputs.quality);
  const unsigned temporal = inputs.temporal->thisFrame(inputs.quality.temporal, resolution);
  const VkExtent2D sparse = CloudTemporal::sparseSize(resolution, temporal);
  const engine::ImageHandle target =
      graph.createImage("cloud sparse target", engine::ImageDesc::image2D(sparse.width, sparse.height, CloudMarchPass::kLowTargetFormat));
  const MarchImages marched = march_.add(graph, {target, engine::LoadOp::Clear, depth, resolution}, frames, inputs.quality,
                                         inputs.viewUniforms, inputs.view, inputs.clusters, inputs.tiny);
  const glm::mat4 viewProjection = inputs.view.viewProjection();
  const VkRect2D covered = coveredRect(frames, viewProjection, resolution);
  if (inputs.quality.renderScale >= 1.0)  // resolved onto the colour: at full resolution there is nothing to upsample
    return inputs.temporal->resolve(graph, marched, resolution, covered, temporal, inputs.viewUniforms, inputs.view, depth, color)
        .scene;
  const ResolvedClouds resolved =
      inputs.temporal->resolve(graph, marched, resolution, covered, temporal, inputs.viewUniforms, inputs.view, depth);
  return upsample_.addComposite(graph, color, resolved.clouds, depth, upsampledRect(covered, resolution, {full.width, full.height}),
                                inputs.viewUniforms, resolved.sceneDistance);
}

}  // namespace clouds
