// vkclouds::Context::Impl::recordShadows: the clouds' shadow map for the
// host's ground lighting, after this frame's simulation and light work.
#include <algorithm>
#include <string>

#include "engine/core/input_error.h"
#include "modules/clouds/api/api_errors.h"
#include "modules/clouds/api/context_impl.h"
#include "modules/clouds/api/conversion.h"

namespace vkclouds {

void Context::Impl::recordShadows(VkCommandBuffer cmd, const View& publicView, ShadowMap& map) {
  if (cmd == VK_NULL_HANDLE) throw engine::InputError("the command buffer is null");
  const clouds::CloudView view = clouds::api::toModule(publicView);
  const uint32_t texels = quality.shadowMapSize;
  if (texels > gpu->limits().maxImageDimension2D)
    throw clouds::api::MissingFeatureError("a shadow map of " + std::to_string(texels) + " texels exceeds the device's 2D images (" +
                                           std::to_string(gpu->limits().maxImageDimension2D) + ")");
  // A frame recordShadows began and no record() ended (a host drawing shadows alone): it ends here.
  if (shadowsOpen) endFrame();
  clouds::api::FrameSlot& slot = beginFrame(cmd);
  shadowsOpen = true;
  castsShadows = true;
  if (!slot.shadow || slot.shadow->desc().extent.width != texels) {  // the slot's last frame finished: free to replace
    slot.shadow = std::make_unique<engine::Image>(
        *gpu,
        engine::ImageDesc::image2D(texels, texels, clouds::CloudShadowPass::kFormat,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
        "cloud shadow map");
    slot.shadowState = {};
  }
  const clouds::ShadowMapFrame frame =
      clouds::shadowMapFrame(view.cameraPosition, view.sunDirection, quality.shadowDistance, texels);

  engine::RenderGraph graph;
  engine::ImportedImage imported = engine::importOf(*slot.shadow, slot.shadowState);
  imported.hasHandOff = true;
  const engine::AccessInfo& read = engine::accessInfo(engine::Access::VertexSampled);
  imported.handOff = {read.layout, read.stages, read.accesses};
  const engine::ImageHandle target = graph.importImage("cloud shadow map", imported);
  // The clouds in view step and light first (the shadow is of this frame's light); the others cast with their last light.
  clouds::api::FrameClouds frames = addCloudPasses(graph, view);
  std::vector<clouds::ShadowCaster> casters;
  std::size_t next = 0;
  for (auto& [id, entry] : cloudsById) {
    clouds::CloudInstance& cloud = *entry.instance;
    if (!entry.culled) {
      const clouds::CloudFrame& f = frames.visible[next++];
      casters.push_back({f.light, f.boxMin, f.boxSize, f.tinySlot});
    } else if (cloud.light().lit()) {  // never lit (never in view): no light to cast with yet
      auto light = frames.lights.find(id);
      if (light == frames.lights.end()) light = frames.lights.emplace(id, cloud.light().importImage(graph)).first;
      casters.push_back({light->second, cloud.boxMin(std::max(0.0, seconds - entry.addedAt)), cloud.boxSize()});
    }
  }
  const clouds::TinyShadowInputs tiny{frames.tinyAtlas.light, tinyAtlas->sampler(), &slot.tinyShadows};
  shadows->add(graph, "cloud shadows", target, casters, frame, view.sunDirection, &tiny);
  graph.execute({*gpu, cmd, slot.transients, slot.timer.supported() ? &slot.timer : nullptr});
  lastShadowSlot = &slot;

  map.image = slot.shadow->get();
  map.view = slot.shadow->view();
  map.format = clouds::CloudShadowPass::kFormat;
  map.size = texels;
  map.layout = read.layout;
  map.stages = read.stages;
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) map.worldToMap[column * 4 + row] = static_cast<float>(frame.worldToMap[column][row]);
}

}  // namespace vkclouds
