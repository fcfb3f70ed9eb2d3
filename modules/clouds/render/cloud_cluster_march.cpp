#include "modules/clouds/render/cloud_cluster_march.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "modules/clouds/render/cloud_march_pass.h"

namespace clouds {

ClusterBlocks::ClusterBlocks(engine::GpuContext& context, uint32_t capacity)
    : capacity_(capacity),
      stride_((sizeof(shared::ClusterUniforms) + context.limits().minUniformBufferOffsetAlignment - 1) /
              context.limits().minUniformBufferOffsetAlignment * context.limits().minUniformBufferOffsetAlignment),
      buffer_(context, {stride_ * capacity, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, engine::MemoryUsage::HostUpload},
              "cloud cluster blocks") {}

VkDeviceSize ClusterBlocks::write(uint32_t index, const shared::ClusterUniforms& block) {
  if (index >= capacity_) throw std::logic_error("cluster block " + std::to_string(index) + " of " + std::to_string(capacity_));
  const VkDeviceSize offset = stride_ * index;
  std::memcpy(static_cast<std::byte*>(buffer_.mapped()) + offset, &block, sizeof(block));
  return offset;
}

ClusterMarch::ClusterMarch(engine::GpuContext& context) : context_(context) {}

shared::ClusterUniforms ClusterMarch::blockOf(const std::vector<const CloudFrame*>& clouds, const CloudQuality& quality,
                                              uint64_t frameIndex, VkExtent2D size) {
  if (clouds.size() < 2 || clouds.size() > shared::kMaxClusterClouds)
    throw std::logic_error("a cluster of " + std::to_string(clouds.size()) + " clouds");
  shared::ClusterUniforms block{};
  double lod = 0.0;  // the finest of the members' (one step length serves them all)
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    lod = std::max(lod, clouds[i]->lod);
    const CloudFrame& cloud = *clouds[i];
    const Scattering& s = cloud.scattering;
    shared::ClusterCloud& c = block.clouds[i];
    c.boxMin = glm::vec4(glm::vec3(cloud.boxMin), 0.0f);
    c.boxSize = glm::vec4(glm::vec3(cloud.boxSize), 0.0f);
    c.optics = glm::vec4(static_cast<float>(s.extinction), static_cast<float>(s.albedo), static_cast<float>(s.ambient), cloud.blend);
    const MultipleScattering& m = s.multiple;
    c.phase = glm::vec4(static_cast<float>(s.phase.g1), static_cast<float>(s.phase.g2), static_cast<float>(s.phase.weight2),
                        static_cast<float>(m.ordersWeight()));
    const bool escape = m.escapes();
    const double meanCosine = s.phase.meanCosine();
    c.model = glm::vec4(escape ? 1.0f : 0.0f, escape ? static_cast<float>(m.escape) : 0.0f,
                        escape ? static_cast<float>(escapeSkyExponent(s.albedo, meanCosine)) : 0.0f,
                        m.model == ScatteringModel::Orders ? 1.0f : 0.0f);
    for (int octave = 0; octave < m.octaves; ++octave) {  // the rest stay 0: no weight
      const int v = octave / 4, k = octave % 4;
      c.octaveExponent[v][k] = static_cast<float>(m.octaveExponent(octave, s.albedo, meanCosine));
      c.octaveWeight[v][k] = static_cast<float>(m.octaveWeight(octave, s.albedo));
      c.octaveAsymmetry[v][k] = static_cast<float>(m.octaveAsymmetry(octave));
    }
    c.cells = glm::vec4(glm::vec3(cloud.grid.x, cloud.grid.y, cloud.grid.z) / glm::vec3(cloud.boxSize),
                        static_cast<float>(cloud.orientation));
  }
  block.march = glm::uvec4(quality.maxSteps, static_cast<uint32_t>(frameIndex), size.width, size.height);
  block.params = glm::vec4(static_cast<float>(quality.transmittanceCutoff), static_cast<float>(quality.samplesPerVoxel * lod),
                           quality.jitter ? 1.0f : 0.0f, static_cast<float>(clouds.size()));
  return block;
}

const engine::Pipeline& ClusterMarch::pipeline(VkFormat format, const std::vector<const CloudFrame*>& clouds) const {
  int octaves = 1;
  for (const CloudFrame* cloud : clouds) octaves = std::max(octaves, cloud->scattering.multiple.octaves);
  auto variants = pipelines_.find(format);
  if (variants == pipelines_.end())
    variants = pipelines_
                   .try_emplace(format, context_,
                                cloudCompositingPipeline("cloud cluster march", cloudShader("cloud_march_cluster.frag"), 0, format, true))
                   .first;
  return variants->second.get({static_cast<uint32_t>(clouds.size()), static_cast<uint32_t>(octaves)});
}

void ClusterMarch::draw(VkCommandBuffer cmd, const engine::PassResources& r, VkFormat format,
                        const std::vector<const CloudFrame*>& clouds, VkBuffer viewUniforms, engine::ImageHandle depth,
                        VkBuffer blocks, VkDeviceSize offset, const MarchSamplers& samplers) const {
  const engine::Pipeline& p = pipeline(format, clouds);
  p.bind(cmd);
  engine::DescriptorWriter writer(p);
  writer.buffer(0, viewUniforms).image(1, r.view(depth), samplers.depth).buffer(2, blocks, offset, sizeof(shared::ClusterUniforms));
  for (uint32_t i = 0; i < shared::kMaxClusterClouds; ++i) {
    const CloudFrame& cloud = *clouds[i < clouds.size() ? i : 0];  // unused bindings: the first cloud's images
    writer.image(3 + i, r.view(cloud.pairs), samplers.density)
        .image(3 + shared::kMaxClusterClouds + i, r.view(cloud.light), samplers.light)
        .image(3 + 2 * shared::kMaxClusterClouds + i, r.view(cloud.skyOrders), samplers.light);
  }
  writer.push(cmd);
  context_.vk().CmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace clouds
