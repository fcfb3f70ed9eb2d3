#include "samples/sky_scene/sky_renderer.h"

#include <iostream>

#include "engine/gpu/context.h"
#include "engine/scene/gltf_loader.h"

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
}

bool SkyRenderer::drawFrame(engine::FrameRecorder& recorder, engine::RenderTarget& target, const engine::Camera& camera,
                            double seconds) {
  if (!target.acquire()) return false;
  VkCommandBuffer cmd = recorder.begin();  // waits for the previous frame: uniforms are free to rewrite
  uniforms_.write(engine::makeFrameUniforms(camera, settings_.environment, target.extent(), seconds, frames_));

  engine::RenderGraph graph;
  const engine::ImageHandle output = target.importOutput(graph);
  engine::ImageHandle hdr = sky_.add(graph, target.extent(), uniforms_.get());
  const engine::TerrainPass::Output scene = terrain_.add(graph, hdr, terrainMesh_.get(), uniforms_.get());
  const engine::ImageHandle toned = tonemap_.add(graph, scene.color, output, settings_.tonemap);
  target.addOutputPass(graph, toned);

  graph.execute({context_, cmd, transients_, &recorder.timer()});
  recorder.submit(target.submitSync());
  target.finishFrame();
  ++frames_;
  return true;
}

}  // namespace sky_scene
