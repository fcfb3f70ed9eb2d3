// vkclouds::Context::Impl's use of the tiny clouds' atlas (tiny_cloud_atlas.h):
// which clouds in view are a few pixels across, and which of them the atlas
// holds a copy of as they are this frame.
#include <algorithm>

#include "modules/clouds/api/context_impl.h"
#include "modules/clouds/render/cloud_march_pass.h"

namespace vkclouds {
namespace {

// What the atlas's copy of a cloud would be of, made now.
clouds::TinyCopyOf copyNow(clouds::CloudInstance& cloud) {
  return {cloud.density(), &cloud.light(), cloud.description().placement.orientation, cloud.steps(), cloud.lightUpdates()};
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
  // Copies go first to the clouds with none to draw from (a copy two steps or light updates behind counts as none),
  // then to those whose copy is one behind, which is drawn as it is until its turn: the instances of a simulation
  // all fall behind at its step, and 1024 instances of 32 simulations asked more than the 32 copies a frame.
  struct Due {
    std::size_t index;
    clouds::TinyCopyOf now;
    std::optional<glm::uvec4> behind;  // its slot, where its copy is one behind, not gone
  };
  std::vector<Due> due;
  for (std::size_t i : tiny) {
    clouds::CloudFrame& cloud = frame.visible[i];
    const clouds::TinyCopyOf now = copyNow(*visible[i].instance);
    cloud.tinySlot = tinyAtlas->current(visible[i].id, now, cloud);
    if (!cloud.tinySlot) due.push_back({i, now, tinyAtlas->behind(visible[i].id, now, cloud)});
  }
  std::stable_sort(due.begin(), due.end(), [](const Due& a, const Due& b) { return !a.behind && b.behind; });
  for (const Due& d : due) {
    clouds::CloudFrame& cloud = frame.visible[d.index];
    const uint64_t id = visible[d.index].id;
    if (tinyAtlas->mayBake(id)) {
      cloud.tinySlot = tinyAtlas->queueBake(id, d.now, cloud);
    } else if (d.behind) {
      cloud.tinySlot = d.behind;
      cloud.blend = 1.0f;  // the state its copy holds last, where the density's blend was on the pair before
    }
  }
  for (std::size_t i : tiny) lastStats.tinyClouds += frame.visible[i].tinySlot.has_value();
  frame.tinyAtlas = tinyAtlas->addPasses(graph);
}

}  // namespace vkclouds
