#include "modules/clouds/render/tiny_cloud_march.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "modules/clouds/render/cloud_march_pass.h"

namespace clouds {

glm::vec4 rectangleInClipSpace(VkRect2D r, VkExtent2D size) {
  const glm::vec2 lo(r.offset.x, r.offset.y), extent(r.extent.width, r.extent.height), whole(size.width, size.height);
  return glm::vec4(lo / whole * 2.0f - 1.0f, (lo + extent) / whole * 2.0f - 1.0f);
}

std::vector<uint32_t> marchConstants(const MultipleScattering& multiple) {
  const int octaves = multiple.octaves;
  if (octaves < 1 || octaves > static_cast<int>(shared::kMaxScatteringOctaves))
    throw std::logic_error("cloud march: " + std::to_string(octaves) + " multiple-scattering octaves");
  const bool escape = multiple.escapes();
  // One octave never raises the light; the escape model's exponents are not halves.
  const bool halving = !escape && octaves > 1 && multiple.attenuation == 0.5;
  const uint32_t model = multiple.model == ScatteringModel::Orders ? 2u : escape ? 1u : 0u;  // the shader's kEscapeModel
  return {static_cast<uint32_t>(octaves), halving ? 1u : 0u, model};
}

const engine::Pipeline& TinyCloudMarch::pipeline(VkFormat format, const MultipleScattering& multiple) const {
  auto variants = pipelines_.find(format);
  if (variants == pipelines_.end()) {
    engine::GraphicsPipelineDesc desc = cloudCompositingPipeline("tiny cloud march", cloudShader("tiny_cloud_march.frag"), 0, format, true);
    desc.vertexSpirv = cloudShader("tiny_cloud_march.vert");
    variants = pipelines_.try_emplace(format, context_, std::move(desc)).first;
  }
  return variants->second.get(marchConstants(multiple));
}

void TinyCloudMarch::draw(VkCommandBuffer cmd, const engine::PassResources& r, const engine::Pipeline& pipeline,
                          VkBuffer viewUniforms, engine::ImageHandle depth, VkSampler depthSampler, const TinyCloudInputs& inputs,
                          uint32_t first, uint32_t count) const {
  pipeline.bind(cmd);
  engine::DescriptorWriter(pipeline)
      .buffer(0, viewUniforms)
      .image(1, r.view(inputs.atlas.density), inputs.sampler)
      .image(2, r.view(inputs.atlas.light), inputs.sampler)
      .image(3, r.view(depth), depthSampler)
      .buffer(4, inputs.draws->buffer())
      .push(cmd);
  context_.vk().CmdDraw(cmd, 6 * count, 1, 6 * first, 0);  // six vertices a cloud (tiny_cloud_march.vert.glsl)
}

}  // namespace clouds
