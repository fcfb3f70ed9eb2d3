#pragma once
// Marching tiny clouds from the atlas (tiny_cloud_atlas.h): a run of them in
// the march's far-to-near order is one instanced draw of rectangles over
// their pixels (tiny_cloud_march.*.glsl), the per-instance data in a storage
// buffer of the frame in flight.
#include <map>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/pipeline_variants.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/light/scattering.h"
#include "modules/clouds/render/tiny_cloud_atlas.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

// A frame in flight's per-instance data of the batched marches (host-visible).
class TinyCloudDraws {
 public:
  TinyCloudDraws(engine::GpuContext& context, uint32_t capacity);
  uint32_t capacity() const { return capacity_; }
  VkBuffer buffer() const { return buffer_.get(); }
  void write(uint32_t index, const shared::TinyCloudDraw& draw);

 private:
  uint32_t capacity_;
  engine::Buffer buffer_;
};

// What the march needs to draw the frame's tiny clouds from the atlas.
struct TinyCloudInputs {
  TinyAtlasFrame atlas;
  VkSampler sampler = VK_NULL_HANDLE;  // the atlas's
  TinyCloudDraws* draws = nullptr;
};

// The march's specialization constants for `multiple`: its octaves, whether each halves the extinction, its model.
std::vector<uint32_t> marchConstants(const MultipleScattering& multiple);

class TinyCloudMarch {
 public:
  explicit TinyCloudMarch(engine::GpuContext& context) : context_(context) {}
  // Created before recording.
  const engine::Pipeline& pipeline(VkFormat format, const MultipleScattering& multiple) const;
  // Draws instances [first, first + count) of `inputs.draws`.
  void draw(VkCommandBuffer cmd, const engine::PassResources& r, const engine::Pipeline& pipeline, VkBuffer viewUniforms,
            engine::ImageHandle depth, VkSampler depthSampler, const TinyCloudInputs& inputs, uint32_t first,
            uint32_t count) const;

 private:
  engine::GpuContext& context_;
  mutable std::map<VkFormat, engine::PipelineVariants<engine::GraphicsPipelineDesc>> pipelines_;  // a cache, per format
};

}  // namespace clouds
