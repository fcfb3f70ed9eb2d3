#pragma once
// Drawing a cluster of interpenetrating clouds (cloud_clusters.h) in one
// march: the cloud_march_cluster.frag pipeline for a target format and a
// cloud count, and the per-frame uniform blocks that carry the clouds.
#include <map>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/pipeline_variants.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/render/cloud_instance.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

// Room for `capacity` clusters' uniform blocks in a frame (host-visible): a
// frame in flight needs its own. Blocks are written when the pass is added.
class ClusterBlocks {
 public:
  ClusterBlocks(engine::GpuContext& context, uint32_t capacity);
  uint32_t capacity() const { return capacity_; }
  VkBuffer buffer() const { return buffer_.get(); }
  // Writes block `index`; returns its offset in buffer().
  VkDeviceSize write(uint32_t index, const shared::ClusterUniforms& block);

 private:
  uint32_t capacity_;
  VkDeviceSize stride_;
  engine::Buffer buffer_;
};

// The samplers the march reads with.
struct MarchSamplers {
  VkSampler density, light, depth;
};

class ClusterMarch {
 public:
  explicit ClusterMarch(engine::GpuContext& context);

  // The uniform block of `clouds` (2 to kMaxClusterClouds).
  static shared::ClusterUniforms blockOf(const std::vector<const CloudFrame*>& clouds, const CloudQuality& quality,
                                         uint64_t frameIndex, VkExtent2D size);
  // The pipeline for `clouds`, created before recording.
  const engine::Pipeline& pipeline(VkFormat format, const std::vector<const CloudFrame*>& clouds) const;
  void draw(VkCommandBuffer cmd, const engine::PassResources& r, VkFormat format, const std::vector<const CloudFrame*>& clouds,
            VkBuffer viewUniforms, engine::ImageHandle depth, VkBuffer blocks, VkDeviceSize offset,
            const MarchSamplers& samplers) const;

 private:
  engine::GpuContext& context_;
  mutable std::map<VkFormat, engine::PipelineVariants<engine::GraphicsPipelineDesc>> pipelines_;
};

}  // namespace clouds
