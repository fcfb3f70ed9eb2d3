#pragma once
// Marching tiny clouds from the atlas (tiny_cloud_atlas.h): a run of them in
// the march's far-to-near order is one draw of rectangles over
// their pixels (tiny_cloud_march.*.glsl), the per-cloud data in a storage
// buffer of the frame in flight.
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/pipeline_variants.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/light/scattering.h"
#include "modules/clouds/render/tiny_cloud_atlas.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

// A frame in flight's per-cloud data of a batched draw (host-visible storage buffer), written as the pass is added.
template <typename Draw>
class FrameDraws {
 public:
  FrameDraws(engine::GpuContext& context, uint32_t capacity, const char* name)
      : capacity_(capacity),
        buffer_(context, {sizeof(Draw) * capacity, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, engine::MemoryUsage::HostUpload}, name) {}
  uint32_t capacity() const { return capacity_; }
  VkBuffer buffer() const { return buffer_.get(); }
  void write(uint32_t index, const Draw& draw) {
    if (index >= capacity_) throw std::logic_error(buffer_.name() + ": draw " + std::to_string(index) + " of " + std::to_string(capacity_));
    std::memcpy(static_cast<std::byte*>(buffer_.mapped()) + sizeof(Draw) * index, &draw, sizeof(Draw));
  }

 private:
  uint32_t capacity_;
  engine::Buffer buffer_;
};
using TinyCloudDraws = FrameDraws<shared::TinyCloudDraw>;
using TinyShadowDraws = FrameDraws<shared::TinyShadowDraw>;

// The rectangle `r` of an image of `size` texels in normalized device coordinates: x0, y0, x1, y1.
glm::vec4 rectangleInClipSpace(VkRect2D r, VkExtent2D size);

// What the march needs to draw the frame's tiny clouds from the atlas.
struct TinyCloudInputs {
  TinyAtlasFrame atlas;
  VkSampler sampler = VK_NULL_HANDLE;  // the atlas's
  TinyCloudDraws* draws = nullptr;
};

// What the shadow map needs to draw the casters whose copy the atlas holds (ShadowCaster::tinySlot).
struct TinyShadowInputs {
  engine::ImageHandle atlasLight;
  VkSampler sampler = VK_NULL_HANDLE;  // the atlas's
  TinyShadowDraws* draws = nullptr;
};

// The march's specialization constants for `multiple`: its octaves, whether each halves the extinction, its model.
std::vector<uint32_t> marchConstants(const MultipleScattering& multiple);

class TinyCloudMarch {
 public:
  explicit TinyCloudMarch(engine::GpuContext& context) : context_(context) {}
  // Created before recording.
  const engine::Pipeline& pipeline(VkFormat format, const MultipleScattering& multiple) const;
  // Draws clouds [first, first + count) of `inputs.draws`.
  void draw(VkCommandBuffer cmd, const engine::PassResources& r, const engine::Pipeline& pipeline, VkBuffer viewUniforms,
            engine::ImageHandle depth, VkSampler depthSampler, const TinyCloudInputs& inputs, uint32_t first,
            uint32_t count) const;

 private:
  engine::GpuContext& context_;
  mutable std::map<VkFormat, engine::PipelineVariants<engine::GraphicsPipelineDesc>> pipelines_;  // a cache, per format
};

}  // namespace clouds
