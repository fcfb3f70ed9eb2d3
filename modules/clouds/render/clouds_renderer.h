#pragma once
// The clouds module in a frame: a function from handles to handles.
//
//   hdr = clouds.add(graph, hdr, depth, instances, inputs);
//
// Each cloud adds its simulation and light passes; then the clouds are ray
// marched over the HDR image (full resolution) or into a half-resolution
// image composited with an edge-aware upsample.
#include <vector>

#include "modules/clouds/render/cloud_march_pass.h"
#include "modules/clouds/render/cloud_upsample.h"

namespace clouds {

struct CloudFrameInputs {
  VkBuffer frameUniforms = VK_NULL_HANDLE;
  engine::shared::FrameUniforms frame{};
  double seconds = 0.0;
  uint64_t frameIndex = 0;
  CloudQuality quality;
};

class CloudsRenderer {
 public:
  explicit CloudsRenderer(engine::GpuContext& context) : pipelines_(context), march_(context), upsample_(context) {}

  const CloudPipelines& pipelines() const { return pipelines_; }

  engine::ImageHandle add(engine::RenderGraph& graph, engine::ImageHandle hdr, engine::ImageHandle depth,
                          const std::vector<CloudInstance*>& clouds, const CloudFrameInputs& inputs) const;

 private:
  CloudPipelines pipelines_;
  CloudMarchPass march_;
  CloudUpsample upsample_;
};

}  // namespace clouds
