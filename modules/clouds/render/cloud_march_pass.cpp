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

CloudMarchPass::CloudMarchPass(engine::GpuContext& context) : context_(context), clusterMarch_(context) {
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
  const int octaves = multiple.octaves;
  if (octaves < 1 || octaves > static_cast<int>(shared::kMaxScatteringOctaves))
    throw std::logic_error("cloud march: " + std::to_string(octaves) + " multiple-scattering octaves");
  const bool escape = multiple.escapes();
  // One octave never raises the light; the escape model's exponents are not halves.
  const bool halving = !escape && octaves > 1 && multiple.attenuation == 0.5;
  auto variants = pipelines_.find(format);
  if (variants == pipelines_.end())
    variants = pipelines_
                   .try_emplace(format, context_,
                                cloudCompositingPipeline("cloud march", cloudShader("cloud_march.frag"),
                                                         sizeof(shared::CloudDrawPush), format, true))
                   .first;
  const uint32_t model = multiple.model == ScatteringModel::Orders ? 2u : escape ? 1u : 0u;  // the shader's kEscapeModel
  return variants->second.get({static_cast<uint32_t>(octaves), halving ? 1u : 0u, model});
}

MarchImages CloudMarchPass::add(engine::RenderGraph& graph, const MarchTarget& target, const std::vector<CloudFrame>& clouds,
                                const CloudQuality& quality, VkBuffer viewUniforms, const CloudView& view,
                                ClusterBlocks* clusters) const {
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
  struct Unit {
    std::vector<std::size_t> clouds;
    VkDeviceSize blockOffset = 0;  // of a cluster's uniform block
  };
  std::vector<Unit> units;
  uint32_t blocks = 0;
  for (std::vector<std::size_t>& members :
       compositeUnits(boxes, view.cameraPosition, clusters ? shared::kMaxClusterClouds : 1)) {
    if (members.size() > 1 && blocks < clusters->capacity()) {
      std::vector<const CloudFrame*> unit;
      for (std::size_t i : members) unit.push_back(&drawn[i]);
      const VkDeviceSize offset = clusters->write(blocks++, ClusterMarch::blockOf(unit, quality, view.frameIndex, size));
      clusterMarch_.pipeline(format, unit);  // created before recording
      units.push_back({std::move(members), offset});
      continue;
    }
    for (std::size_t i : members) units.push_back({{i}});  // no room left: one by one, in distance order
  }
  for (const CloudFrame& cloud : drawn) pipelineFor(format, cloud.scattering.multiple);  // created before recording
  const VkBuffer blockBuffer = clusters ? clusters->buffer() : VK_NULL_HANDLE;
  const MarchSamplers samplers{densitySampler_.get(), clampSampler_.get(), depthSampler_.get()};
  const Data& pass = graph.addPass<Data>(
      "clouds",
      [&](engine::PassBuilder& b, Data& d) {
        b.read(target.depth, engine::Access::FragmentSampled);
        // Instances share a density: each resource is declared once.
        std::set<std::pair<uint32_t, uint32_t>> images, buffers;
        for (const CloudFrame& cloud : drawn) {
          for (const engine::ImageHandle image : {cloud.pairs, cloud.light, cloud.skyOrders})
            if (images.insert({image.index, image.version}).second) b.read(image, engine::Access::FragmentSampled);
          if (buffers.insert({cloud.support.buffer.index, cloud.support.buffer.version}).second)
            b.read(cloud.support.buffer, engine::Access::FragmentSampled);
        }
        d.color = b.colorAttachment(target.color, target.load, VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}});
        const engine::ImageHandle cloudDepth = b.createImage(
            "cloud depth", engine::ImageDesc::image2D(targetSize.width, targetSize.height, kCloudDepthFormat));
        d.cloudDepth = b.colorAttachment(cloudDepth, engine::LoadOp::Clear, VkClearColorValue{{0.0f, 0.0f, 0.0f, 0.0f}});
      },
      [this, drawn, units, target, quality, viewUniforms, viewProjection, frameIndex = view.frameIndex, size, targetSize,
       sparse, format, blockBuffer, samplers](const engine::PassResources& r, const Data&, VkCommandBuffer cmd) {
        const engine::Pipeline* bound = nullptr;
        for (const Unit& unit : units) {
          // Only the pixels of the content: elsewhere the ray meets no density.
          const VkRect2D scissor = sparse ? grown(coveredRect(subset(drawn, unit.clouds), viewProjection, targetSize), targetSize)
                                          : coveredRect(subset(drawn, unit.clouds), viewProjection, size);
          if (scissor.extent.width == 0 || scissor.extent.height == 0) continue;
          context_.vk().CmdSetScissor(cmd, 0, 1, &scissor);
          if (unit.clouds.size() > 1) {
            std::vector<const CloudFrame*> members;
            for (std::size_t i : unit.clouds) members.push_back(&drawn[i]);
            clusterMarch_.draw(cmd, r, format, members, viewUniforms, target.depth, blockBuffer, unit.blockOffset, samplers);
            bound = nullptr;
            continue;
          }
          const CloudFrame& cloud = drawn[unit.clouds.front()];
          const engine::Pipeline& pipeline = pipelineFor(format, cloud.scattering.multiple);
          if (&pipeline != bound) pipeline.bind(cmd);
          bound = &pipeline;
          engine::DescriptorWriter(pipeline)
              .buffer(0, viewUniforms)
              .image(1, r.view(cloud.pairs), samplers.density)
              .image(2, r.view(cloud.light), samplers.light)
              .image(3, r.view(target.depth), samplers.depth)
              .texelBuffer(4, cloud.support.view)
              .image(5, r.view(cloud.skyOrders), samplers.light)
              .push(cmd);
          pipeline.push(cmd, drawPushOf(cloud, quality, frameIndex, size));
          context_.vk().CmdDraw(cmd, 3, 1, 0, 0);
        }
      });
  return {pass.color, pass.cloudDepth};
}

}  // namespace clouds
