#include "modules/clouds/render/cloud_temporal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/gpu/context.h"
#include "engine/gpu/core_shaders.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/cloud_render_interface.h"

namespace clouds {
namespace {

// A fresh sample's share against history that agrees with it (the jitter averages over frames), and the change of
// the pixel (relative to its radiance) from which it replaces its history instead.
constexpr float kFreshWeight = 0.5f;
constexpr float kFreshChange = 0.1f;

// Frame k marches the pixel where a Bayer matrix holds k: consecutive frames land far apart in the block.
glm::ivec2 bayerPixel(uint32_t edge, uint64_t frame) {
  static constexpr int kBayer2[4][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  static constexpr int kBayer4[16][2] = {{0, 0}, {2, 2}, {2, 0}, {0, 2}, {1, 1}, {3, 3}, {3, 1}, {1, 3},
                                         {1, 0}, {3, 2}, {3, 0}, {1, 2}, {0, 1}, {2, 3}, {2, 1}, {0, 3}};
  if (edge == 2) return {kBayer2[frame % 4][0], kBayer2[frame % 4][1]};
  if (edge == 4) return {kBayer4[frame % 16][0], kBayer4[frame % 16][1]};
  return {0, 0};
}

engine::GraphicsPipelineDesc resolvePipeline() {
  engine::GraphicsPipelineDesc desc;
  desc.name = "cloud resolve";
  desc.vertexSpirv = engine::coreShader("fullscreen.vert");
  desc.fragmentSpirv = cloudShader("cloud_resolve.frag");
  desc.pushConstantSize = sizeof(shared::ResolvePush);
  desc.colorFormats = {CloudMarchPass::kLowTargetFormat, kSceneDistanceFormat};
  return desc;
}

// The resolve that also draws onto the scene's `format` colour. Both attachments blend alike (no independent
// blending needed): onto the history, cleared to "no cloud" (0, 0, 0, 1), the blend writes the resolved value
// exactly (src.rgb + 0 src.a, 1 src.a).
engine::GraphicsPipelineDesc resolveOntoScenePipeline(VkFormat format) {
  engine::GraphicsPipelineDesc desc = cloudCompositingPipeline("cloud resolve onto scene", cloudShader("cloud_resolve_onto_scene.frag"),
                                                               sizeof(shared::ResolvePush), CloudMarchPass::kLowTargetFormat);
  desc.colorFormats.push_back(format);
  return desc;
}

}  // namespace

CloudTemporal::CloudTemporal(engine::GpuContext& context)
    : context_(context),
      pipeline_(engine::createGraphicsPipeline(context, resolvePipeline())),
      nearest_(engine::createSampler(context, {VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                               VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                     "cloud resolve nearest")),
      linear_(engine::createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                              VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                    "cloud resolve history")) {}

uint32_t CloudTemporal::blockEdge(unsigned temporal) {
  if (temporal == 1 || temporal == 4 || temporal == 16) return temporal == 1 ? 1 : temporal == 4 ? 2 : 4;
  throw std::invalid_argument("temporal " + std::to_string(temporal) + ": 1, 4 or 16");
}

bool CloudTemporal::holds(VkExtent2D resolution) const {
  if (!history_) return false;
  const VkExtent3D size = history_->images[0].extent();
  return size.width == resolution.width && size.height == resolution.height;
}

unsigned CloudTemporal::thisFrame(unsigned temporal, VkExtent2D resolution) const {
  return hasHistory_ && holds(resolution) ? temporal : 1;
}

glm::vec4 CloudTemporal::marchPixels(unsigned temporal) const {
  const uint32_t edge = blockEdge(temporal);
  const glm::ivec2 pixel = bayerPixel(edge, frames_);
  return {static_cast<float>(edge), static_cast<float>(pixel.x), static_cast<float>(pixel.y), 0.0f};
}

VkExtent2D CloudTemporal::sparseSize(VkExtent2D resolution, unsigned temporal) {
  const uint32_t edge = blockEdge(temporal);
  return {(resolution.width + edge - 1) / edge, (resolution.height + edge - 1) / edge};
}

const engine::Pipeline& CloudTemporal::ontoScene(VkFormat format) const {
  auto found = ontoScene_.find(format);
  if (found == ontoScene_.end())
    found = ontoScene_.emplace(format, engine::createGraphicsPipeline(context_, resolveOntoScenePipeline(format))).first;
  return found->second;
}

ResolvedClouds CloudTemporal::resolve(engine::RenderGraph& graph, const MarchImages& sparse, VkExtent2D resolution, VkRect2D area,
                                      unsigned temporal, VkBuffer viewUniforms, const CloudView& view, engine::ImageHandle depth,
                                      engine::ImageHandle scene) {
  if (!holds(resolution)) {
    replaced_ = std::move(history_);
    history_ = std::make_shared<History>();
    for (std::size_t i = 0; i < history_->images.size(); ++i)
      history_->images[i] = engine::Image(
          context_,
          engine::ImageDesc::image2D(resolution.width, resolution.height, CloudMarchPass::kLowTargetFormat,
                                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT),
          "cloud history " + std::to_string(i));
    hasHistory_ = false;
  }
  const std::size_t current = frames_ % 2, last = 1 - current;
  History& h = *history_;
  const engine::ImageHandle into = graph.importImage("cloud history", engine::importOf(h.images[current], h.tracking[current]));
  const engine::ImageHandle from = graph.importImage("cloud last history", engine::importOf(h.images[last], h.tracking[last]));
  const glm::vec4 pixels = marchPixels(temporal);
  const VkExtent3D sparseExtent = graph.imageDesc(sparse.color).extent;
  shared::ResolvePush push{};
  push.previousViewProjection = previousViewProjection_;
  push.pattern = glm::ivec4(static_cast<int>(pixels.x), static_cast<int>(pixels.y), static_cast<int>(pixels.z),
                            hasHistory_ && temporal > 1 ? 1 : 0);
  push.sizes = glm::vec4(static_cast<float>(resolution.width), static_cast<float>(resolution.height),
                         static_cast<float>(sparseExtent.width), static_cast<float>(sparseExtent.height));
  // A sun that moved relights every cloud: history is then clamped everywhere, fully from 0.05 degrees a frame.
  const double sunTurn = glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(view.sunDirection), previousSun_), -1.0, 1.0)));
  // Against a fixed half for every fresh sample, the scene set's error at full resolution fell from 0.137 to 0.106
  // and a pan's difference from marching every pixel by a third, for a still view's flicker 0.073 -> 0.088
  // (docs/clouds_rendering.md, "Temporal reprojection").
  push.params = glm::vec4(kFreshWeight, static_cast<float>(std::clamp(sunTurn / 0.05, 0.0, 1.0)), kFreshChange, 0.0f);
  push.texel = glm::vec4(texelSizeOf(resolution), 0.0f, 0.0f);
  const engine::Pipeline& pipeline = scene.valid() ? ontoScene(graph.imageDesc(scene).format) : pipeline_;  // before recording
  struct Data {
    engine::ImageHandle resolved, color, depth, history, scene, sceneDepth, sceneDistance;
  };
  const Data& pass = graph.addPass<Data>(
      "cloud resolve",
      [&](engine::PassBuilder& b, Data& d) {
        d.color = b.read(sparse.color, engine::Access::FragmentSampled);
        d.depth = b.read(sparse.cloudDepth, engine::Access::FragmentSampled);
        d.history = b.read(from, engine::Access::FragmentSampled);
        d.resolved = b.colorAttachment(into, engine::LoadOp::Clear, VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}});  // no cloud
        if (scene.valid()) {
          d.scene = b.colorAttachment(scene, engine::LoadOp::Load);
          return;
        }
        // Outside `area` the composite reads this only where every texel it weighs holds no cloud: any value will do.
        d.sceneDepth = b.read(depth, engine::Access::FragmentSampled);
        d.sceneDistance = b.colorAttachment(
            b.createImage("cloud scene distance", engine::ImageDesc::image2D(resolution.width, resolution.height, kSceneDistanceFormat)),
            engine::LoadOp::Clear);
      },
      [this, &pipeline, push, area, viewUniforms](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        if (area.extent.width == 0 || area.extent.height == 0) return;
        context_.vk().CmdSetScissor(cmd, 0, 1, &area);  // outside every cloud's box nothing to resolve
        pipeline.bind(cmd);
        engine::DescriptorWriter writer(pipeline);
        writer.buffer(0, viewUniforms)
            .image(1, r.view(d.color), nearest_.get())
            .image(2, r.view(d.depth), nearest_.get())
            .image(3, r.view(d.history), linear_.get());
        if (d.sceneDepth.valid()) writer.image(4, r.view(d.sceneDepth), nearest_.get());
        writer.push(cmd);
        pipeline.push(cmd, push);
        context_.vk().CmdDraw(cmd, 3, 1, 0, 0);
      });
  previousViewProjection_ = view.viewProjection();
  previousSun_ = glm::normalize(view.sunDirection);
  hasHistory_ = true;
  ++frames_;
  return {pass.resolved, pass.scene, pass.sceneDistance};
}

}  // namespace clouds
