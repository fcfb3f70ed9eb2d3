#include "modules/clouds/render/cloud_shadow_map.h"

#include <algorithm>
#include <cmath>

#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "modules/clouds/cloud_shaders.h"
#include "modules/clouds/render/cloud_march_pass.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

std::pair<glm::dvec3, glm::dvec3> sunPlaneAxes(const glm::dvec3& sun) {
  // Any pair for a sun straight up.
  const glm::dvec3 reference = std::abs(sun.y) < 0.999 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
  const glm::dvec3 u = glm::normalize(glm::cross(reference, sun));
  return {u, glm::cross(sun, u)};
}

ShadowMapFrame shadowMapFrame(const glm::dvec3& camera, const glm::dvec3& sun, double metres, uint32_t texels) {
  const auto [u, v] = sunPlaneAxes(sun);
  // Snapped to whole texels across the map: the texels stay put in the world as the camera moves.
  const double texel = metres / texels;
  const glm::dvec2 centre(std::round(glm::dot(camera, u) / texel) * texel, std::round(glm::dot(camera, v) / texel) * texel);
  ShadowMapFrame frame;
  frame.origin = centre.x * u + centre.y * v + glm::dot(camera, sun) * sun;
  frame.axisU = u * metres;
  frame.axisV = v * metres;
  frame.texels = texels;
  // u = (p - origin) . U / metres + 0.5, v likewise; GLM is column-major: m[column][row].
  glm::dmat4 m(0.0);
  for (int axis = 0; axis < 3; ++axis) {
    m[axis][0] = u[axis] / metres;
    m[axis][1] = v[axis] / metres;
  }
  m[3][0] = 0.5 - glm::dot(frame.origin, u) / metres;
  m[3][1] = 0.5 - glm::dot(frame.origin, v) / metres;
  m[3][3] = 1.0;
  frame.worldToMap = m;
  return frame;
}

namespace {

// dst *= alpha: the compositing blend with a black source.
engine::GraphicsPipelineDesc shadowPipeline() {
  return cloudCompositingPipeline("cloud shadow", cloudShader("cloud_shadow.frag"), sizeof(shared::CloudShadowPush),
                                  CloudShadowPass::kFormat);
}
engine::GraphicsPipelineDesc tinyShadowPipeline() {
  engine::GraphicsPipelineDesc desc = cloudCompositingPipeline("tiny cloud shadow", cloudShader("tiny_cloud_shadow.frag"),
                                                               sizeof(shared::CloudShadowPush), CloudShadowPass::kFormat);
  desc.vertexSpirv = cloudShader("tiny_cloud_shadow.vert");
  return desc;
}

// The map texels the box's shadow falls on.
VkRect2D footprint(const ShadowMapFrame& frame, const glm::dvec3& boxMin, const glm::dvec3& boxSize) {
  glm::dvec2 lo(1e30), hi(-1e30);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p = boxMin + boxSize * glm::dvec3(corner & 1, (corner >> 1) & 1, corner >> 2);
    const glm::dvec2 uv(frame.worldToMap * glm::dvec4(p, 1.0));
    lo = glm::min(lo, uv);
    hi = glm::max(hi, uv);
  }
  const double n = frame.texels;
  const auto x0 = static_cast<int32_t>(std::clamp(std::floor(lo.x * n) - 1.0, 0.0, n));
  const auto y0 = static_cast<int32_t>(std::clamp(std::floor(lo.y * n) - 1.0, 0.0, n));
  const auto x1 = static_cast<int32_t>(std::clamp(std::ceil(hi.x * n) + 1.0, 0.0, n));
  const auto y1 = static_cast<int32_t>(std::clamp(std::ceil(hi.y * n) + 1.0, 0.0, n));
  return {{x0, y0}, {static_cast<uint32_t>(std::max(0, x1 - x0)), static_cast<uint32_t>(std::max(0, y1 - y0))}};
}

}  // namespace

CloudShadowPass::CloudShadowPass(engine::GpuContext& context)
    : context_(context),
      pipeline_(engine::createGraphicsPipeline(context, shadowPipeline())),
      tinyPipeline_(engine::createGraphicsPipeline(context, tinyShadowPipeline())),
      lightSampler_(engine::createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                          "cloud shadow light")) {}

engine::ImageHandle CloudShadowPass::add(engine::RenderGraph& graph, std::string name, engine::ImageHandle map,
                                         const std::vector<ShadowCaster>& casters, const ShadowMapFrame& frame,
                                         const glm::dvec3& sun, const TinyShadowInputs* tiny) const {
  struct Data {
    engine::ImageHandle map;
  };
  struct Draw {
    ShadowCaster caster;
    VkRect2D scissor;
  };
  std::vector<Draw> draws;
  uint32_t batched = 0;  // casters drawn from the atlas, in one draw
  const uint32_t capacity = tiny && tiny->atlasLight.valid() ? tiny->draws->capacity() : 0;
  for (const ShadowCaster& caster : casters) {
    const VkRect2D scissor = footprint(frame, caster.boxMin, caster.boxSize);
    if (scissor.extent.width == 0 || scissor.extent.height == 0) continue;
    if (caster.tinySlot && batched < capacity) {
      tiny->draws->write(batched++, {glm::vec4(glm::vec3(caster.boxMin), 0.0f), glm::vec4(glm::vec3(caster.boxSize), 0.0f),
                                     rectangleInClipSpace(scissor, {frame.texels, frame.texels}), *caster.tinySlot});
      continue;
    }
    draws.push_back({caster, scissor});
  }
  const TinyShadowInputs batch = batched > 0 ? *tiny : TinyShadowInputs{};
  return graph.addPass<Data>(
      std::move(name),
      [&](engine::PassBuilder& b, Data& d) {
        for (const Draw& draw : draws) b.read(draw.caster.light, engine::Access::FragmentSampled);
        if (batched > 0) b.read(batch.atlasLight, engine::Access::FragmentSampled);
        d.map = b.colorAttachment(map, engine::LoadOp::Clear, VkClearColorValue{{1.0f, 1.0f, 1.0f, 1.0f}});
      },
      [this, draws, frame, sun, batched, batch](const engine::PassResources& r, const Data&, VkCommandBuffer cmd) {
        shared::CloudShadowPush push{};
        push.origin = glm::vec4(glm::vec3(frame.origin), 0.0f);
        push.axisU = glm::vec4(glm::vec3(frame.axisU), 0.0f);
        push.axisV = glm::vec4(glm::vec3(frame.axisV), 0.0f);
        push.sun = glm::vec4(glm::vec3(sun), 0.0f);
        push.size = glm::uvec4(frame.texels, frame.texels, 0u, 0u);
        if (batched > 0) {
          const VkRect2D whole{{0, 0}, {frame.texels, frame.texels}};
          context_.vk().CmdSetScissor(cmd, 0, 1, &whole);
          tinyPipeline_.bind(cmd);
          engine::DescriptorWriter(tinyPipeline_)
              .image(0, r.view(batch.atlasLight), batch.sampler)
              .buffer(1, batch.draws->buffer())
              .push(cmd);
          tinyPipeline_.push(cmd, push);
          context_.vk().CmdDraw(cmd, 6 * batched, 1, 0, 0);  // six vertices a caster (tiny_cloud_shadow.vert.glsl)
        }
        if (!draws.empty()) pipeline_.bind(cmd);
        for (const Draw& draw : draws) {
          context_.vk().CmdSetScissor(cmd, 0, 1, &draw.scissor);
          engine::DescriptorWriter(pipeline_).image(0, r.view(draw.caster.light), lightSampler_.get()).push(cmd);
          push.boxMin = glm::vec4(glm::vec3(draw.caster.boxMin), 0.0f);
          push.boxSize = glm::vec4(glm::vec3(draw.caster.boxSize), 0.0f);
          pipeline_.push(cmd, push);
          context_.vk().CmdDraw(cmd, 3, 1, 0, 0);
        }
      }).map;
}

}  // namespace clouds
