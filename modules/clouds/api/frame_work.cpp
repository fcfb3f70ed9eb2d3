// vkclouds::Context::Impl's per-frame work: which clouds the view needs and
// how much of their due simulation and light work runs (cloud_schedule.h),
// once a frame, by recordShadows or record, whichever comes first.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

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
  struct Visible {
    clouds::api::CloudEntry* entry;
    double seconds;         // the cloud's own clock
    double densitySeconds;  // its density's clock
  };
  const bool work = updatedFrame != recordedFrames;  // else recordShadows ran it: only what the march samples
  updatedFrame = recordedFrames;
  std::vector<Visible> visible;
  std::vector<clouds::WorkDemand> demands;
  std::set<const void*> demanded;  // densities whose steps are asked for (once, by their first cloud in view)
  const glm::mat4 viewProjection = view.viewProjection();
  if (work) {
    lastStats = {};
    lastStats.clouds = static_cast<uint32_t>(cloudsById.size());
  }
  for (auto& [id, entry] : cloudsById) {
    const double cloudSeconds = std::max(0.0, seconds - entry.addedAt);
    const double densitySeconds = std::max(0.0, seconds - entry.densityAddedAt);
    const glm::dvec3 boxMin = entry.instance->boxMin(cloudSeconds), boxSize = entry.instance->boxSize();
    if (work) {
      entry.culled = !clouds::boxInView(viewProjection, view.cameraPosition, boxMin, boxSize, quality.maxDistance);
      lastStats.culled += entry.culled;  // its simulation pauses unless another cloud of it is in view
      if (entry.culled) entry.stepsWaited = entry.lightWaited = 0;  // it waits for nothing while out of view
    }
    if (entry.culled) continue;
    setLevelOfDetail(*entry.instance, view, cloudSeconds);  // record() knows its target's lines: set again there
    clouds::WorkDemand demand;
    if (work) {
      demand = entry.instance->demand(cloudSeconds, densitySeconds, view.sunDirection, quality.catchUpSteps);
      if (!demanded.insert(entry.instance->density()).second) demand.steps = 0;
      const VkRect2D rect = clouds::projectedRect(viewProjection, boxMin, boxSize, kPriorityExtent);
      const double pixels = static_cast<double>(rect.extent.width) * rect.extent.height;
      demand.priority = clouds::workPriority(pixels, entry.stepsWaited);
      demand.lightPriority = clouds::workPriority(pixels, entry.lightWaited);
    }
    visible.push_back({&entry, cloudSeconds, densitySeconds});
    demands.push_back(demand);
  }
  const std::vector<clouds::WorkGrant> grants =
      work ? clouds::grantWork(demands, quality.updateBudgetMs) : std::vector<clouds::WorkGrant>(visible.size());
  std::map<const void*, clouds::DensityFrame> densities;  // this frame's, once for the clouds that share one
  std::vector<clouds::CloudFrame> frames;
  for (std::size_t i = 0; i < visible.size(); ++i) {
    clouds::CloudInstance& cloud = *visible[i].entry->instance;
    const uint64_t stepsBefore = cloud.steps(), lightsBefore = cloud.lightUpdates();
    auto density = densities.find(cloud.density());
    const bool first = density == densities.end();
    if (first)
      density = densities
                    .emplace(cloud.density(), cloud.addDensityPasses(graph, visible[i].densitySeconds, grants[i].steps,
                                                                     quality.catchUpSteps))
                    .first;
    frames.push_back(cloud.addPasses(graph, visible[i].seconds, view.sunDirection, density->second, grants[i].light));
    if (!work) continue;
    const auto steps = first ? static_cast<uint32_t>(cloud.steps() - stepsBefore) : 0u;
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
