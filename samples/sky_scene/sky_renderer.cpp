#include "samples/sky_scene/sky_renderer.h"

#include <iostream>

#include <glm/gtc/packing.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/context.h"
#include "engine/passes/readback_pass.h"
#include "engine/scene/gltf_loader.h"
#include "samples/sky_scene/clouds_adapter.h"

namespace sky_scene {

SkyRenderer::SkyRenderer(engine::GpuContext& context, const SceneSettings& settings, VkFormat outputFormat)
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
  for (std::size_t i = 0; i < settings.clouds.size(); ++i) {
    const std::size_t source = i < settings.densityOf.size() ? settings.densityOf[i] : i;
    vkclouds::CloudId id;
    if (source == i)
      throwOnError(clouds_->addCloud(settings.clouds[i], id));
    else if (source < i) {
      throwOnError(clouds_->addInstance(cloudIds_[source], settings.clouds[i].placement, id));
      throwOnError(clouds_->setOptics(id, settings.clouds[i].optics));  // an instance may scatter differently
    } else
      throw std::logic_error("cloud " + std::to_string(i) + " shows a later cloud's simulation");
    cloudIds_.push_back(id);
  }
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
    throwOnError(clouds_->recordShadows(cmd, view, map));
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
  const VkExtent2D extent = target.extent();
  if (captureHdr) {
    const VkDeviceSize bytes = engine::levelZeroBytes(graph.imageDesc(hdr));
    if (hdrReadback_.size() != bytes)
      hdrReadback_ = engine::Buffer(context_, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryUsage::HostReadback}, "hdr readback");
    engine::addReadbackPass(graph, "hdr readback", hdr, hdrReadback_, hdrReadbackState_);
  }
  engine::ImageHandle toned = tonemap_.add(graph, hdr, output, settings_.tonemap);
  if (overlay) toned = overlay(graph, toned);
  target.addOutputPass(graph, toned);

  graph.execute({context_, cmd, transients_, &recorder.timer()});
  recorder.submit(target.submitSync());
  target.finishFrame();
  ++frames_;
  std::vector<engine::ScopeTime> cloudTimes;  // of the last frame the module has timestamps of
  for (const vkclouds::PassTime& pass : clouds_->lastFrameTimes()) cloudTimes.push_back({pass.name, pass.milliseconds});
  cloudStats_.add(cloudTimes);
  if (captureHdr) {
    recorder.finish();
    const auto* halves = static_cast<const uint16_t*>(hdrReadback_.mapped());
    capture->hdrPixels.resize(std::size_t{extent.width} * extent.height * 4);
    for (std::size_t i = 0; i < capture->hdrPixels.size(); ++i) capture->hdrPixels[i] = glm::unpackHalf1x16(halves[i]);
  }
  return true;
}

}  // namespace sky_scene
