#include "samples/sky_scene/sky_renderer.h"

#include <cstring>
#include <iostream>
#include <stdexcept>
#include <utility>

#include <glm/gtc/packing.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/context.h"
#include "engine/passes/readback_pass.h"
#include "engine/platform/progress_line.h"
#include "engine/scene/gltf_loader.h"
#include "samples/sky_scene/clouds_adapter.h"

namespace sky_scene {
namespace {

// A capture's copy of `image`, into `buffer` (made to fit on the first capture or a resize).
void addCaptureReadback(engine::RenderGraph& graph, engine::ImageHandle image, const std::string& name, engine::Buffer& buffer,
                        engine::ResourceState& state, engine::GpuContext& context) {
  const VkDeviceSize bytes = engine::levelZeroBytes(graph.imageDesc(image));
  if (buffer.size() != bytes) {
    buffer = engine::Buffer(context, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryUsage::HostReadback}, name);
    state = {};
  }
  engine::addReadbackPass(graph, name, image, buffer, state);
}

// An 8-bit output read back, as RGBA (a window's swapchain is often BGRA).
engine::Rgba8Image rgba8Of(const engine::Buffer& buffer, VkExtent2D extent, VkFormat format) {
  const bool bgra = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
  if (!bgra && format != VK_FORMAT_R8G8B8A8_UNORM && format != VK_FORMAT_R8G8B8A8_SRGB)
    throw std::runtime_error("a capture of the output reads 8-bit RGBA or BGRA, not format " + std::to_string(format));
  engine::Rgba8Image image{extent.width, extent.height, std::vector<uint8_t>(std::size_t{extent.width} * extent.height * 4)};
  std::memcpy(image.pixels.data(), buffer.mapped(), image.pixels.size());
  if (bgra)
    for (std::size_t p = 0; p < image.pixels.size(); p += 4) std::swap(image.pixels[p], image.pixels[p + 2]);
  return image;
}

}  // namespace

SkyRenderer::SkyRenderer(engine::GpuContext& context, const SceneSettings& settings, VkFormat outputFormat,
                         WarmUpProgress progressShown)
    : context_(context),
      settings_(settings),
      uniforms_(context),
      sky_(context),
      terrain_(context),
      tonemap_(context, outputFormat),
      transients_(context) {
  if (!settings.terrain.empty()) {
    engine::GltfLoadResult loaded = engine::loadGltf(settings.terrain);
    for (const std::string& warning : loaded.warnings) std::cerr << "warning: " << warning << "\n";
    if (!loaded.mesh.primitives.empty())
      terrainMesh_ = std::make_unique<engine::GpuMesh>(context, loaded.mesh, settings.terrain.filename().string());
  }
  vkclouds::ContextDesc desc;
  desc.device = hostDeviceOf(context);
  desc.framesInFlight = 1;  // FrameRecorder::begin waits for the previous frame
  desc.quality = settings.quality;
  throwOnError(vkclouds::Context::create(desc, clouds_));
  // Warm-ups run as the clouds are added: the line names the cloud warming up while it does.
  engine::ProgressLine progress("warm-up before the first frame", settings.clouds.size(), std::cerr,
                                progressShown == WarmUpProgress::OnTerminal && engine::stderrIsTerminal());
  bool warmedUp = false;
  for (std::size_t i = 0; i < settings.clouds.size(); ++i) {
    const std::size_t source = i < settings.densityOf.size() ? settings.densityOf[i] : i;
    const std::string where = "clouds[" + std::to_string(i) + "]";
    vkclouds::CloudId id;
    if (source == i) {
      const vkclouds::CloudDesc& cloud = settings.clouds[i];
      if (!cloud.isStatic && cloud.simulation.warmUpSteps > 0) {
        warmedUp = true;
        progress.update(i, "cloud " + std::to_string(i) + ": " + std::to_string(cloud.simulation.warmUpSteps) +
                               " CA steps at " + std::to_string(cloud.simulation.gridX) + "x" +
                               std::to_string(cloud.simulation.gridY) + "x" + std::to_string(cloud.simulation.gridZ));
      }
      throwOnError(clouds_->addCloud(cloud, id), where);
    } else if (source < i) {
      throwOnError(clouds_->addInstance(cloudIds_[source], settings.clouds[i].placement, id), where);
      throwOnError(clouds_->setOptics(id, settings.clouds[i].optics));  // an instance may scatter differently
    } else
      throw std::logic_error("cloud " + std::to_string(i) + " shows a later cloud's simulation");
    cloudIds_.push_back(id);
  }
  if (warmedUp) progress.update(settings.clouds.size());
}

void SkyRenderer::restartCloud(uint32_t index) {
  throwOnError(clouds_->updateCloud(cloudIds_.at(index), settings_.clouds[index]));
  for (uint32_t i = 0; i < settings_.densityOf.size(); ++i) {
    if (i == index || settings_.densityOf[i] != index) continue;
    throwOnError(clouds_->removeCloud(cloudIds_[i]));  // an instance keeps the simulation it was made from
    throwOnError(clouds_->addInstance(cloudIds_[index], settings_.clouds[i].placement, cloudIds_[i]));
    throwOnError(clouds_->setOptics(cloudIds_[i], settings_.clouds[i].optics));
  }
}

bool SkyRenderer::drawFrame(engine::FrameRecorder& recorder, engine::RenderTarget& target, const engine::Camera& camera,
                            double seconds, FrameCapture* capture, const Overlay& overlay) {
  if (!target.acquire()) return false;
  VkCommandBuffer cmd = recorder.begin();  // waits for the previous frame: uniforms are free to rewrite
  engine::shared::FrameUniforms frame =
      engine::makeFrameUniforms(camera, settings_.environment, target.extent(), seconds, frames_);
  const vkclouds::View view = viewOf(camera, settings_.environment, target.extent(), frames_);
  const bool clouds = clouds_->cloudCount() > 0;
  if (clouds) throwOnError(clouds_->update(seconds));

  engine::RenderGraph graph;
  const engine::ImageHandle output = target.importOutput(graph);
  engine::ResourceState shadowState;
  engine::ImageHandle sunVisibility;
  if (clouds && settings_.cloudShadows) {  // recorded first: the terrain samples it
    vkclouds::ShadowMap map;
    // The clouds' steps and light updates run here, before the graph's passes: a scope of its own, or frame
    // times would leave them out.
    const uint32_t scope = recorder.timer().begin(cmd, kCloudWorkScope);
    throwOnError(clouds_->recordShadows(cmd, view, map));
    recorder.timer().end(cmd, scope);
    sunVisibility = importShadowMap(graph, map, shadowState);
    frame.sunShadowMatrix = glm::make_mat4(map.worldToMap);
    frame.sunShadow = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
  }
  uniforms_.write(frame);
  const engine::TerrainPass::Output scene = terrain_.add(
      graph, {target.extent(), terrainMesh_.get(), uniforms_.get(),
              engine::viewPointOf(camera, {target.extent().width, target.extent().height}, settings_.terrainDetail), &sky_,
              sunVisibility});
  engine::ImageHandle hdr = scene.color;
  if (clouds) hdr = addCloudsPass(graph, *clouds_, hdr, scene.depth, view);
  const bool captureHdr = capture && capture->hdr;
  const FrameCapture::Ldr ldr = capture ? capture->ldr : FrameCapture::Ldr::None;
  const VkExtent2D extent = target.extent();
  if (captureHdr) addCaptureReadback(graph, hdr, "hdr readback", hdrReadback_, hdrReadbackState_, context_);
  engine::ImageHandle toned = tonemap_.add(graph, hdr, output, settings_.tonemap);
  if (ldr == FrameCapture::Ldr::View) addCaptureReadback(graph, toned, "view readback", ldrReadback_, ldrReadbackState_, context_);
  if (overlay) toned = overlay(graph, toned);
  if (ldr == FrameCapture::Ldr::Output) addCaptureReadback(graph, toned, "output readback", ldrReadback_, ldrReadbackState_, context_);
  const VkFormat outputFormat = graph.imageDesc(toned).format;
  target.addOutputPass(graph, toned);

  graph.execute({context_, cmd, transients_, &recorder.timer()});
  recorder.submit(target.submitSync());
  target.finishFrame();
  ++frames_;
  lastCloudTimes_.clear();
  for (const vkclouds::PassTime& pass : clouds_->lastFrameTimes()) lastCloudTimes_.push_back({pass.name, pass.milliseconds});
  cloudStats_.add(lastCloudTimes_);
  if (captureHdr || ldr != FrameCapture::Ldr::None) recorder.finish();
  if (captureHdr) {
    const auto* halves = static_cast<const uint16_t*>(hdrReadback_.mapped());
    capture->hdrPixels.resize(std::size_t{extent.width} * extent.height * 4);
    for (std::size_t i = 0; i < capture->hdrPixels.size(); ++i) capture->hdrPixels[i] = glm::unpackHalf1x16(halves[i]);
  }
  if (ldr != FrameCapture::Ldr::None) capture->ldrImage = rgba8Of(ldrReadback_, extent, outputFormat);
  return true;
}

}  // namespace sky_scene
