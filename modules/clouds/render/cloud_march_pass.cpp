#include "modules/clouds/render/cloud_march_pass.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/core_shaders.h"
#include "modules/clouds/cloud_shaders.h"
#include "modules/clouds/render/cloud_clusters.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

VkRect2D projectedRect(const glm::mat4& viewProjection, const glm::dvec3& boxMin, const glm::dvec3& boxSize, VkExtent2D extent) {
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p = boxMin + boxSize * glm::dvec3(corner & 1, (corner >> 1) & 1, corner >> 2);
    const glm::vec4 clip = viewProjection * glm::vec4(glm::vec3(p), 1.0f);
    if (clip.w <= 1e-3f) return {{0, 0}, extent};  // behind the camera: the box may cover anything
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  const float w = static_cast<float>(extent.width), h = static_cast<float>(extent.height);
  const auto x0 = static_cast<int32_t>(std::clamp(std::floor((lo.x * 0.5f + 0.5f) * w) - 1.0f, 0.0f, w));
  const auto y0 = static_cast<int32_t>(std::clamp(std::floor((lo.y * 0.5f + 0.5f) * h) - 1.0f, 0.0f, h));
  const auto x1 = static_cast<int32_t>(std::clamp(std::ceil((hi.x * 0.5f + 0.5f) * w) + 1.0f, 0.0f, w));
  const auto y1 = static_cast<int32_t>(std::clamp(std::ceil((hi.y * 0.5f + 0.5f) * h) + 1.0f, 0.0f, h));
  return {{x0, y0}, {static_cast<uint32_t>(std::max(0, x1 - x0)), static_cast<uint32_t>(std::max(0, y1 - y0))}};
}

namespace {

bool hasContent(const CloudFrame& cloud) { return glm::all(glm::greaterThan(cloud.contentSize, glm::dvec3(0.0))); }

// A rectangle one pixel wider on every side, within `extent`.
VkRect2D grown(VkRect2D r, VkExtent2D extent) {
  if (r.extent.width == 0 || r.extent.height == 0) return r;
  const int32_t x0 = std::max(r.offset.x - 1, 0), y0 = std::max(r.offset.y - 1, 0);
  const int32_t x1 = std::min(r.offset.x + static_cast<int32_t>(r.extent.width) + 1, static_cast<int32_t>(extent.width));
  const int32_t y1 = std::min(r.offset.y + static_cast<int32_t>(r.extent.height) + 1, static_cast<int32_t>(extent.height));
  return {{x0, y0}, {static_cast<uint32_t>(x1 - x0), static_cast<uint32_t>(y1 - y0)}};
}

std::vector<CloudFrame> subset(const std::vector<CloudFrame>& clouds, const std::vector<std::size_t>& indices) {
  std::vector<CloudFrame> chosen;
  for (std::size_t i : indices) chosen.push_back(clouds[i]);
  return chosen;
}

shared::CloudDrawPush drawPushOf(const CloudFrame& cloud, const CloudQuality& quality, uint64_t frameIndex, VkExtent2D size) {
  const Scattering& s = cloud.scattering;
  shared::CloudDrawPush push{};
  push.boxMin = glm::vec4(glm::vec3(cloud.boxMin), static_cast<float>(quality.transmittanceCutoff));
  push.boxSize = glm::vec4(glm::vec3(cloud.boxSize), static_cast<float>(quality.samplesPerVoxel * cloud.lod));
  push.optics = glm::vec4(static_cast<float>(s.extinction), static_cast<float>(s.albedo), static_cast<float>(s.ambient), cloud.blend);
  push.phase = glm::vec4(static_cast<float>(s.phase.g1), static_cast<float>(s.phase.g2), static_cast<float>(s.phase.weight2),
                         quality.jitter ? 1.0f : 0.0f);
  push.march = glm::uvec4(quality.maxSteps, static_cast<uint32_t>(frameIndex), size.width, size.height);
  push.cells = glm::vec4(glm::vec3(cloud.grid.x, cloud.grid.y, cloud.grid.z) / glm::vec3(cloud.boxSize),
                         static_cast<float>(s.multiple.ordersWeight()));
  push.bricks = glm::uvec4(cloud.bricks.x, cloud.bricks.y, cloud.bricks.z, cloud.orientation);
  push.multiple = glm::vec4(static_cast<float>(s.multiple.attenuation), static_cast<float>(s.multiple.contribution),
                            static_cast<float>(s.multiple.eccentricity), static_cast<float>(s.multiple.escape));
  return push;
}

}  // namespace

VkRect2D coveredRect(const std::vector<CloudFrame>& clouds, const glm::mat4& viewProjection, VkExtent2D extent) {
  int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = 0, y1 = 0;
  for (const CloudFrame& cloud : clouds) {
    if (!hasContent(cloud)) continue;
    const VkRect2D r = projectedRect(viewProjection, cloud.contentMin, cloud.contentSize, extent);
    if (r.extent.width == 0 || r.extent.height == 0) continue;
    x0 = std::min(x0, r.offset.x);
    y0 = std::min(y0, r.offset.y);
    x1 = std::max(x1, r.offset.x + static_cast<int32_t>(r.extent.width));
    y1 = std::max(y1, r.offset.y + static_cast<int32_t>(r.extent.height));
  }
  if (x1 <= x0 || y1 <= y0) return {{0, 0}, {0, 0}};
  return {{x0, y0}, {static_cast<uint32_t>(x1 - x0), static_cast<uint32_t>(y1 - y0)}};
}

VkRect2D upsampledRect(VkRect2D lowRect, VkExtent2D low, VkExtent2D full) {
  if (lowRect.extent.width == 0 || lowRect.extent.height == 0) return {{0, 0}, {0, 0}};
  // Full pixel p reads the low texels floor((p + 0.5) low / full - 0.5) and the one after: texel t reaches the
  // pixels within one texel of its own, at full / low pixels a texel.
  auto span = [](int32_t first, uint32_t count, uint32_t lowSize, uint32_t fullSize) {
    const double scale = static_cast<double>(fullSize) / lowSize;
    const auto from = static_cast<int32_t>(std::floor((first - 1) * scale));
    const auto to = static_cast<int32_t>(std::ceil((first + static_cast<int32_t>(count) + 1) * scale));
    const int32_t lo = std::clamp(from, 0, static_cast<int32_t>(fullSize)), hi = std::clamp(to, 0, static_cast<int32_t>(fullSize));
    return std::pair{lo, static_cast<uint32_t>(hi - lo)};
  };
  const auto [x, width] = span(lowRect.offset.x, lowRect.extent.width, low.width, full.width);
  const auto [y, height] = span(lowRect.offset.y, lowRect.extent.height, low.height, full.height);
  return {{x, y}, {width, height}};
}

engine::GraphicsPipelineDesc cloudCompositingPipeline(std::string name, std::span<const uint32_t> fragmentSpirv,
                                                      uint32_t pushConstantSize, VkFormat format, bool withCloudDepth) {
  engine::GraphicsPipelineDesc desc;
  desc.name = std::move(name);
  desc.vertexSpirv = engine::coreShader("fullscreen.vert");
  desc.fragmentSpirv = fragmentSpirv;
  desc.pushConstantSize = pushConstantSize;
  desc.colorFormats = {format};
  if (withCloudDepth) desc.colorFormats.push_back(kCloudDepthFormat);
  desc.blend = engine::BlendMode::AddScaledByTransmittance;
  return desc;
}

CloudMarchPass::CloudMarchPass(engine::GpuContext& context) : context_(context), clusterMarch_(context), tinyMarch_(context) {
  densitySampler_ = engine::createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, 0.0f,
                                                    VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK},
                                          "cloud density");
  clampSampler_ = engine::createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                  VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                        "cloud light");
  depthSampler_ = engine::createSampler(context, {VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                  VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                        "cloud depth");
}

const engine::Pipeline& CloudMarchPass::pipelineFor(VkFormat format, const MultipleScattering& multiple) const {
  auto variants = pipelines_.find(format);
  if (variants == pipelines_.end())
    variants = pipelines_
                   .try_emplace(format, context_,
                                cloudCompositingPipeline("cloud march", cloudShader("cloud_march.frag"),
                                                         sizeof(shared::CloudDrawPush), format, true))
                   .first;
  return variants->second.get(marchConstants(multiple));
}

MarchImages CloudMarchPass::add(engine::RenderGraph& graph, const MarchTarget& target, const std::vector<CloudFrame>& clouds,
                                const CloudQuality& quality, VkBuffer viewUniforms, const CloudView& view,
                                ClusterBlocks* clusters, const TinyCloudInputs* tiny) const {
  struct Data {
    engine::ImageHandle color, cloudDepth;
  };
  const VkExtent3D extent = graph.imageDesc(target.color).extent;
  const VkExtent2D targetSize{extent.width, extent.height};
  // The rays' spacing (the march resolution) and, for a sparse target, scissors a texel wider (its texels stand
  // for pixels up to a block away).
  const VkExtent2D size = target.resolution.width != 0 ? target.resolution : targetSize;
  const bool sparse = size.width != targetSize.width || size.height != targetSize.height;
  const VkFormat format = graph.imageDesc(target.color).format;
  const glm::mat4 viewProjection = view.viewProjection();

  // Far to near, each unit over the ones behind it: a cloud alone, or a cluster marched together.
  std::vector<CloudFrame> drawn;
  std::vector<CompositeBox> boxes;
  for (const CloudFrame& cloud : clouds)
    if (hasContent(cloud)) {
      drawn.push_back(cloud);
      boxes.push_back({cloud.contentMin, cloud.contentSize});
    }
  // A draw: a cloud alone, a cluster, or a run of tiny clouds from the atlas (the frame's tiny draws [firstTiny,
  // firstTiny + tinyCount), no clouds of its own: their data went into those draws).
  struct Draw {
    std::vector<std::size_t> clouds;
    VkRect2D scissor{};            // only the pixels of the content: elsewhere the ray meets no density
    VkDeviceSize blockOffset = 0;  // of a cluster's uniform block
    const engine::Pipeline* pipeline = nullptr;
    uint32_t firstTiny = 0, tinyCount = 0;
  };
  std::vector<Draw> draws;
  uint32_t blocks = 0, tinyDraws = 0;
  const uint32_t tinyCapacity = tiny && tiny->atlas.density.valid() ? tiny->draws->capacity() : 0;
  auto scissorOf = [&](const std::vector<std::size_t>& members) {
    return sparse ? grown(coveredRect(subset(drawn, members), viewProjection, targetSize), targetSize)
                  : coveredRect(subset(drawn, members), viewProjection, size);
  };
  for (std::vector<std::size_t>& members :
       compositeUnits(boxes, view.cameraPosition, clusters ? shared::kMaxClusterClouds : 1)) {
    if (members.size() > 1 && blocks < clusters->capacity()) {
      const VkRect2D scissor = scissorOf(members);
      if (scissor.extent.width == 0 || scissor.extent.height == 0) continue;
      std::vector<const CloudFrame*> unit;
      for (std::size_t i : members) unit.push_back(&drawn[i]);
      const VkDeviceSize offset = clusters->write(blocks++, ClusterMarch::blockOf(unit, quality, view.frameIndex, size));
      clusterMarch_.pipeline(format, unit);  // created before recording
      draws.push_back({std::move(members), scissor, offset});
      continue;
    }
    for (std::size_t i : members) {  // no room left: one by one, in distance order
      const VkRect2D scissor = scissorOf({i});
      if (scissor.extent.width == 0 || scissor.extent.height == 0) continue;
      const CloudFrame& cloud = drawn[i];
      if (!cloud.tinySlot || tinyDraws >= tinyCapacity) {
        draws.push_back({{i}, scissor, 0, &pipelineFor(format, cloud.scattering.multiple)});  // created before recording
        continue;
      }
      const engine::Pipeline& pipeline = tinyMarch_.pipeline(format, cloud.scattering.multiple);
      if (draws.empty() || draws.back().tinyCount == 0 || draws.back().pipeline != &pipeline)
        draws.push_back({{}, {{0, 0}, targetSize}, 0, &pipeline, tinyDraws});
      shared::TinyCloudDraw batched{drawPushOf(cloud, quality, view.frameIndex, size), {}, *cloud.tinySlot};
      batched.cloud.bricks = glm::uvec4(1u, 1u, 1u, 0u);  // the atlas holds no empty-space flags, and the box's axes
      batched.rect = rectangleInClipSpace(scissor, targetSize);
      tiny->draws->write(tinyDraws++, batched);
      ++draws.back().tinyCount;
    }
  }
  const VkBuffer blockBuffer = clusters ? clusters->buffer() : VK_NULL_HANDLE;
  const MarchSamplers samplers{densitySampler_.get(), clampSampler_.get(), depthSampler_.get()};
  const TinyCloudInputs tinyInputs = tinyDraws > 0 ? *tiny : TinyCloudInputs{};
  const Data& pass = graph.addPass<Data>(
      "clouds",
      [&](engine::PassBuilder& b, Data& d) {
        b.read(target.depth, engine::Access::FragmentSampled);
        // Instances share a density: each resource is declared once.
        std::set<std::pair<uint32_t, uint32_t>> images, buffers;
        for (const Draw& draw : draws) {
          for (std::size_t i : draw.clouds) {  // a run of tiny clouds has none: it reads the atlas
            const CloudFrame& cloud = drawn[i];
            for (const engine::ImageHandle image : {cloud.pairs, cloud.light, cloud.skyOrders})
              if (images.insert({image.index, image.version}).second) b.read(image, engine::Access::FragmentSampled);
            if (buffers.insert({cloud.support.buffer.index, cloud.support.buffer.version}).second)
              b.read(cloud.support.buffer, engine::Access::FragmentSampled);
          }
        }
        if (tinyDraws > 0)
          for (const engine::ImageHandle image : {tinyInputs.atlas.density, tinyInputs.atlas.light})
            b.read(image, engine::Access::FragmentSampled);
        d.color = b.colorAttachment(target.color, target.load, VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}});
        const engine::ImageHandle cloudDepth = b.createImage(
            "cloud depth", engine::ImageDesc::image2D(targetSize.width, targetSize.height, kCloudDepthFormat));
        d.cloudDepth = b.colorAttachment(cloudDepth, engine::LoadOp::Clear, VkClearColorValue{{0.0f, 0.0f, 0.0f, 0.0f}});
      },
      [this, drawn, draws, target, quality, viewUniforms, frameIndex = view.frameIndex, size, format, blockBuffer, samplers,
       tinyInputs](const engine::PassResources& r, const Data&, VkCommandBuffer cmd) {
        const engine::Pipeline* bound = nullptr;
        for (const Draw& draw : draws) {
          context_.vk().CmdSetScissor(cmd, 0, 1, &draw.scissor);
          if (draw.tinyCount > 0) {
            tinyMarch_.draw(cmd, r, *draw.pipeline, viewUniforms, target.depth, samplers.depth, tinyInputs, draw.firstTiny,
                            draw.tinyCount);
            bound = draw.pipeline;
            continue;
          }
          if (draw.clouds.size() > 1) {
            std::vector<const CloudFrame*> members;
            for (std::size_t i : draw.clouds) members.push_back(&drawn[i]);
            clusterMarch_.draw(cmd, r, format, members, viewUniforms, target.depth, blockBuffer, draw.blockOffset, samplers);
            bound = nullptr;
            continue;
          }
          const CloudFrame& cloud = drawn[draw.clouds.front()];
          if (draw.pipeline != bound) draw.pipeline->bind(cmd);
          bound = draw.pipeline;
          engine::DescriptorWriter(*draw.pipeline)
              .buffer(0, viewUniforms)
              .image(1, r.view(cloud.pairs), samplers.density)
              .image(2, r.view(cloud.light), samplers.light)
              .image(3, r.view(target.depth), samplers.depth)
              .texelBuffer(4, cloud.support.view)
              .image(5, r.view(cloud.skyOrders), samplers.light)
              .push(cmd);
          draw.pipeline->push(cmd, drawPushOf(cloud, quality, frameIndex, size));
          context_.vk().CmdDraw(cmd, 3, 1, 0, 0);
        }
      });
  return {pass.color, pass.cloudDepth};
}

}  // namespace clouds
