// vkclouds::Context::Impl's per-frame work: which clouds the view needs and
// how much of their due simulation and light work runs (cloud_schedule.h),
// once a frame, by recordShadows or record, whichever comes first.
#include <algorithm>
#include <cmath>

#include "modules/clouds/api/context_impl.h"

namespace vkclouds {
namespace {
// Priorities compare the share of the view a box covers: any extent ranks them alike.
constexpr VkExtent2D kPriorityExtent{1024, 1024};
}  // namespace

void Context::Impl::setLevelOfDetail(clouds::CloudInstance& cloud, const clouds::CloudView& view, double cloudSeconds) const {
  const glm::dvec3 boxMin = cloud.boxMin(cloudSeconds), boxSize = cloud.boxSize();
  const glm::dvec3 cells = boxSize / glm::dvec3(cloud.grid().x, cloud.grid().y, cloud.grid().z);
  const double distance = glm::length(glm::clamp(view.cameraPosition, boxMin, boxMin + boxSize) - view.cameraPosition);
  cloud.setLevelOfDetail(clouds::levelOfDetail(std::cbrt(cells.x * cells.y * cells.z), distance, std::abs(view.projection[1][1]),
                                               viewportHeight, quality.lodPixelsPerCell, quality.lodMinimum));
}

std::vector<clouds::CloudFrame> Context::Impl::addCloudPasses(engine::RenderGraph& graph, const clouds::CloudView& view) {
  std::vector<clouds::CloudFrame> frames;
  if (updatedFrame == recordedFrames) {  // the work ran this frame (recordShadows): what the march samples, no pass
    for (auto& [id, entry] : cloudsById) {
      if (entry.culled) continue;
      const double cloudSeconds = std::max(0.0, seconds - entry.addedAt);
      setLevelOfDetail(*entry.instance, view, cloudSeconds);  // for this target's lines, which record() knows
      frames.push_back(entry.instance->addPasses(graph, cloudSeconds, view.sunDirection, clouds::WorkGrant{0, false},
                                                 quality.catchUpSteps));
    }
    return frames;
  }
  updatedFrame = recordedFrames;
  struct Visible {
    clouds::api::CloudEntry* entry;
    double seconds;  // the cloud's own clock
  };
  std::vector<Visible> visible;
  std::vector<clouds::WorkDemand> demands;
  const glm::mat4 viewProjection = view.viewProjection();
  lastStats = {};
  lastStats.clouds = static_cast<uint32_t>(cloudsById.size());
  for (auto& [id, entry] : cloudsById) {
    const double cloudSeconds = std::max(0.0, seconds - entry.addedAt);
    const glm::dvec3 boxMin = entry.instance->boxMin(cloudSeconds), boxSize = entry.instance->boxSize();
    entry.culled = !clouds::boxInView(viewProjection, view.cameraPosition, boxMin, boxSize, quality.maxDistance);
    if (entry.culled) {
      ++lastStats.culled;  // its simulation pauses: the clock's steps it misses are forgotten beyond catchUpSteps
      continue;
    }
    setLevelOfDetail(*entry.instance, view, cloudSeconds);
    clouds::WorkDemand demand = entry.instance->demand(cloudSeconds, view.sunDirection, quality.catchUpSteps);
    const VkRect2D rect = clouds::projectedRect(viewProjection, boxMin, boxSize, kPriorityExtent);
    const double pixels = static_cast<double>(rect.extent.width) * rect.extent.height;
    demand.priority = clouds::workPriority(pixels, entry.stepsWaited);
    demand.lightPriority = clouds::workPriority(pixels, entry.lightWaited);
    visible.push_back({&entry, cloudSeconds});
    demands.push_back(demand);
  }
  const std::vector<clouds::WorkGrant> grants = clouds::grantWork(demands, quality.updateBudgetMs);
  for (std::size_t i = 0; i < visible.size(); ++i) {
    clouds::CloudInstance& cloud = *visible[i].entry->instance;
    const uint64_t stepsBefore = cloud.steps(), lightsBefore = cloud.lightUpdates();
    frames.push_back(cloud.addPasses(graph, visible[i].seconds, view.sunDirection, grants[i], quality.catchUpSteps));
    const auto steps = static_cast<uint32_t>(cloud.steps() - stepsBefore);
    const auto lights = static_cast<uint32_t>(cloud.lightUpdates() - lightsBefore);
    // Deferred: due work left for later. Waiting (what raises an item's priority): due and none of it ran.
    clouds::api::CloudEntry& entry = *visible[i].entry;
    entry.stepsWaited = demands[i].steps > 0 && steps == 0 ? entry.stepsWaited + 1 : 0;
    entry.lightWaited = demands[i].light && lights == 0 ? entry.lightWaited + 1 : 0;
    lastStats.deferred += grants[i].steps < demands[i].steps || (demands[i].light && lights == 0);
    lastStats.caSteps += steps;
    lastStats.lightUpdates += lights;
    lastStats.estimatedUpdateMs += steps * demands[i].stepMs + lights * demands[i].lightMs;
  }
  return frames;
}

}  // namespace vkclouds
