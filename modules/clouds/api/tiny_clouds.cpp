// vkclouds::Context::Impl's use of the tiny clouds' atlas (tiny_cloud_atlas.h):
// which clouds in view are a few pixels across, and which of them the atlas
// holds a copy of as they are this frame.
#include <algorithm>

#include "modules/clouds/api/context_impl.h"
#include "modules/clouds/render/cloud_march_pass.h"

namespace vkclouds {
namespace {

// What the atlas's copy of a cloud is of: a step of its density, a light update, a new light volume, another
// simulation or orientation each make a new copy due.
uint64_t copyVersion(clouds::CloudInstance& cloud) {
  uint64_t version = 1469598103934665603ull;
  for (const uint64_t part : {reinterpret_cast<uint64_t>(cloud.density()), cloud.steps(), cloud.lightUpdates(),
                              reinterpret_cast<uint64_t>(&cloud.light()),
                              static_cast<uint64_t>(cloud.description().placement.orientation)})
    version = (version ^ part) * 1099511628211ull;
  return version;
}

}  // namespace

void Context::Impl::useTinyAtlas(engine::RenderGraph& graph, const glm::mat4& viewProjection,
                                 const std::vector<clouds::api::VisibleCloud>& visible, clouds::api::FrameClouds& frame) {
  lastStats.tinyClouds = 0;
  if (quality.tinyCloudPixels <= 0.0) return;
  const VkExtent2D extent{viewportWidth, viewportHeight};
  std::vector<std::size_t> tiny;
  for (std::size_t i = 0; i < frame.visible.size(); ++i) {
    const clouds::CloudFrame& cloud = frame.visible[i];
    const VkRect2D rect = clouds::projectedRect(viewProjection, cloud.boxMin, cloud.boxSize, extent);
    // projectedRect pads a pixel each side; a box reaching behind the camera covers the whole view.
    const double across = std::max(rect.extent.width, rect.extent.height) - 2.0;
    if (across <= quality.tinyCloudPixels && rect.extent.width < extent.width) tiny.push_back(i);
  }
  if (tiny.empty()) return;
  const auto newcomers = static_cast<std::size_t>(
      std::count_if(tiny.begin(), tiny.end(), [&](std::size_t i) { return !tinyAtlas->holds(visible[i].id); }));
  if (std::shared_ptr<void> replaced = tinyAtlas->reserve(tinyAtlas->held() + newcomers))
    retired.add(retireStamp(), std::move(replaced));  // frames in flight may still read the smaller atlas
  for (std::size_t i : tiny) {
    clouds::CloudFrame& cloud = frame.visible[i];
    const uint64_t id = visible[i].id, version = copyVersion(*visible[i].instance);
    cloud.tinySlot = tinyAtlas->current(id, version, cloud);
    if (!cloud.tinySlot && tinyAtlas->mayBake(id)) cloud.tinySlot = tinyAtlas->queueBake(id, version, cloud);
    lastStats.tinyClouds += cloud.tinySlot.has_value();
  }
  frame.tinyAtlas = tinyAtlas->addPasses(graph);
}

}  // namespace vkclouds
