#pragma once
// The clouds' drawing in a frame: a function from handles to handles.
//
//   color = renderer.add(graph, color, depth, frames, inputs);
//
// Given each cloud's frame (its simulation and light passes already added,
// CloudInstance::addPasses), the clouds are ray marched over the colour
// image (full resolution) or into a half-resolution image composited with
// an edge-aware upsample; with temporal reprojection (quality.temporal > 1 and
// a CloudTemporal) a sparse march is resolved against the last frame first
// (at full resolution the resolve draws onto the colour image itself). The
// render scale is the frame's (CloudFrameInputs::quality, RenderScaleChoice).
#include <vector>

#include "modules/clouds/render/cloud_march_pass.h"
#include "modules/clouds/render/cloud_temporal.h"
#include "modules/clouds/render/cloud_upsample.h"
#include "modules/clouds/render/cloud_view.h"

namespace clouds {

struct CloudFrameInputs {
  VkBuffer viewUniforms = VK_NULL_HANDLE;  // CloudViewUniforms of `view`
  ClusterBlocks* clusters = nullptr;       // this frame's: interpenetrating clouds are marched together
  CloudTemporal* temporal = nullptr;       // the view's history; none: every pixel is marched every frame
  CloudView view;
  CloudQuality quality;
  const TinyCloudInputs* tiny = nullptr;   // the atlas of tiny clouds; none: every cloud is marched from its own images
};

class CloudsRenderer {
 public:
  explicit CloudsRenderer(engine::GpuContext& context) : pipelines_(context), march_(context), upsample_(context) {}

  const CloudPipelines& pipelines() const { return pipelines_; }
  // The resolution the clouds are marched at for a colour image of `full` pixels.
  static VkExtent2D marchResolution(VkExtent2D full, const CloudQuality& quality);

  engine::ImageHandle add(engine::RenderGraph& graph, engine::ImageHandle color, engine::ImageHandle depth,
                          const std::vector<CloudFrame>& frames, const CloudFrameInputs& inputs) const;

 private:
  engine::ImageHandle addTemporal(engine::RenderGraph& graph, engine::ImageHandle color, engine::ImageHandle depth,
                                  const std::vector<CloudFrame>& frames, const CloudFrameInputs& inputs) const;

  CloudPipelines pipelines_;
  CloudMarchPass march_;
  CloudUpsample upsample_;
};

}  // namespace clouds
