// vkclouds::Context::Impl's per-frame work: which clouds the view needs and
// how much of their due simulation and light work runs (cloud_schedule.h),
// once a frame, by recordShadows or record, whichever comes first; and the
// shadow of the clouds between each relit cloud and the sun (cloud_occluders.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "modules/clouds/api/context_impl.h"
#include "modules/clouds/render/cloud_occluders.h"

namespace vkclouds {
namespace {
// Priorities compare the share of the view a box covers: any extent ranks them alike.
constexpr VkExtent2D kPriorityExtent{1024, 1024};
// The clouds nearest above a cloud whose shadow its light takes: each holds the shadow of those above it.
constexpr std::size_t kOccluders = 8;

struct Cloud {
  uint64_t id;
  clouds::api::CloudEntry* entry;
  double seconds;         // the cloud's own clock
  double densitySeconds;  // its density's clock
  clouds::SunBox box;     // this frame
};

// What shadows a cloud, as CloudLight::Inputs::sunlitVersion: its casters and how often each was lit (0: none).
uint64_t sunlitVersion(const std::vector<std::size_t>& casters, const std::vector<Cloud>& clouds) {
  uint64_t version = 0;
  for (std::size_t c : casters)
    version = version * 1099511628211ull ^ (clouds[c].id * 0x9E3779B97F4A7C15ull + clouds[c].entry->instance->lightUpdates() + 1);
  return version;
}

// Lights one cloud that is out of view and was never lit, so that it casts its shadow (on the ground, on the clouds
// in view): the nearest within the shadow map's reach, one a frame (a sky of unseen clouds does not spike the first
// frame), with its density as it stands and without the shadows of others (it relights fully once in view).
// Returns whether it lit one.
bool lightOneOutOfView(engine::RenderGraph& graph, const clouds::CloudView& view, const clouds::CloudQuality& quality,
                       double frameSeconds, const std::vector<Cloud>& neverLit, std::map<const void*, clouds::DensityFrame>& densities,
                       clouds::api::FrameClouds& frame) {
  const Cloud* nearest = nullptr;
  double nearestDistance = quality.shadowDistance;
  for (const Cloud& cloud : neverLit) {
    const glm::dvec3 closest = glm::clamp(view.cameraPosition, cloud.box.min, cloud.box.min + cloud.box.size);
    const double distance = glm::length(glm::dvec2(closest.x - view.cameraPosition.x, closest.z - view.cameraPosition.z));
    if (distance <= nearestDistance) {
      nearest = &cloud;
      nearestDistance = distance;
    }
  }
  if (nearest == nullptr) return false;
  clouds::CloudInstance& cloud = *nearest->entry->instance;
  auto density = densities.find(cloud.density());
  if (density == densities.end())
    density = densities.emplace(cloud.density(), cloud.addDensityPasses(graph, nearest->densitySeconds, 0, quality.catchUpSteps)).first;
  const clouds::CloudFrame lit =
      cloud.addPasses(graph, nearest->seconds, frameSeconds, view.sunDirection, density->second, clouds::CloudLight::Allow::Update);
  frame.lights.emplace(nearest->id, lit.light);
  return true;
}

}  // namespace

void Context::Impl::setLevelOfDetail(clouds::CloudInstance& cloud, const clouds::CloudView& view, double cloudSeconds,
                                     bool mayChangeLight) {
  const glm::dvec3 boxMin = cloud.boxMin(cloudSeconds), boxSize = cloud.boxSize();
  const glm::dvec3 cells = boxSize / glm::dvec3(cloud.grid().x, cloud.grid().y, cloud.grid().z);
  const double distance = glm::length(glm::clamp(view.cameraPosition, boxMin, boxMin + boxSize) - view.cameraPosition);
  std::unique_ptr<clouds::CloudLight> replaced = cloud.setLevelOfDetail(
      clouds::levelOfDetail(std::cbrt(cells.x * cells.y * cells.z), distance, std::abs(view.projection[1][1]), viewportHeight,
                            quality.lodPixelsPerCell, quality.lodMinimum),
      quality, mayChangeLight);
  if (replaced) retired.add(retireStamp(), std::shared_ptr<void>(std::move(replaced)));
}

clouds::api::FrameClouds Context::Impl::addCloudPasses(engine::RenderGraph& graph, const clouds::CloudView& view) {
  const bool work = updatedFrame != recordedFrames;  // else recordShadows ran it: only what the march samples
  updatedFrame = recordedFrames;
  const glm::mat4 viewProjection = view.viewProjection();
  if (work) {
    lastStats = {};
    lastStats.clouds = static_cast<uint32_t>(cloudsById.size());
    tinyAtlas->newFrame();
    frameSeconds = workSeconds ? seconds - *workSeconds : 0.0;
    workSeconds = seconds;
  }
  // The clouds in view first, then the culled ones that can still cast a shadow (lit once); and those out of view
  // that were never lit, which have no light to cast a shadow with yet.
  std::vector<Cloud> clouds, culled, neverLit;
  for (auto& [id, entry] : cloudsById) {
    Cloud cloud{id, &entry, std::max(0.0, seconds - entry.addedAt), std::max(0.0, seconds - entry.densityAddedAt), {}};
    cloud.box = {entry.instance->boxMin(cloud.seconds), entry.instance->boxSize()};
    if (work) {
      entry.culled = !clouds::boxInView(viewProjection, view.cameraPosition, cloud.box.min, cloud.box.size, quality.maxDistance);
      lastStats.culled += entry.culled;  // its simulation pauses unless another cloud of it is in view
      if (entry.culled) entry.stepsWaited = entry.lightWaited = 0;  // it waits for nothing while out of view
    }
    if (!entry.culled) {
      setLevelOfDetail(*entry.instance, view, cloud.seconds, work);  // record() knows its target's lines: set again there
      clouds.push_back(cloud);
    } else if (entry.instance->light().lit()) {
      culled.push_back(cloud);
    } else {
      neverLit.push_back(cloud);
    }
  }
  const std::size_t visible = clouds.size();
  clouds.insert(clouds.end(), culled.begin(), culled.end());
  std::vector<clouds::SunBox> boxes;
  for (const Cloud& cloud : clouds) boxes.push_back(cloud.box);
  // Who shadows whom matters only where a light may sweep: in the frame's work, or for a light never computed (the
  // frame's second call, record() after recordShadows, sweeps nothing else).
  const bool maySweep = work || std::any_of(clouds.begin(), clouds.begin() + static_cast<std::ptrdiff_t>(visible),
                                            [](const Cloud& c) { return !c.entry->instance->light().lit(); });
  const std::vector<std::vector<std::size_t>> occluders =
      quality.interCloudShadows && maySweep ? clouds::occludersOf(boxes, view.sunDirection, kOccluders)
                                            : std::vector<std::vector<std::size_t>>(clouds.size());
  // Lights in an order where a cloud comes after those that shadow it: its sunlit map then reads their lights of
  // this frame. Its casters: the occluders lit before it, and the culled ones (their last light).
  const std::vector<std::size_t> order = clouds::lightingOrder(boxes, visible, occluders, view.sunDirection);
  std::vector<std::size_t> rank(clouds.size(), 0);
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = k;
  std::vector<std::vector<std::size_t>> casters(visible);
  for (std::size_t i = 0; i < visible; ++i)
    for (std::size_t c : occluders[i])
      if (c >= visible || rank[c] < rank[i]) casters[i].push_back(c);

  std::vector<clouds::WorkDemand> demands(visible);
  if (work) {
    std::set<const void*> demanded;  // densities whose steps are asked for (once, by their first cloud in view)
    for (std::size_t i = 0; i < visible; ++i) {
      clouds::CloudInstance& cloud = *clouds[i].entry->instance;
      cloud.setShadowing(sunlitVersion(casters[i], clouds));
      clouds::WorkDemand& demand = demands[i];
      demand = cloud.demand(clouds[i].seconds, clouds[i].densitySeconds, view.sunDirection, quality.catchUpSteps);
      if (!demanded.insert(cloud.density()).second) demand.steps = 0;
      const VkRect2D rect = clouds::projectedRect(viewProjection, clouds[i].box.min, clouds[i].box.size, kPriorityExtent);
      const double pixels = static_cast<double>(rect.extent.width) * rect.extent.height;
      demand.priority = clouds::workPriority(pixels, clouds[i].entry->stepsWaited);
      demand.lightPriority = clouds::workPriority(pixels, clouds[i].entry->lightWaited);
    }
  }
  const std::vector<clouds::WorkGrant> grants =
      work ? clouds::grantWork(demands, quality.updateBudgetMs) : std::vector<clouds::WorkGrant>(visible);

  // This frame's densities, once for the clouds that share one, in id order (the first in view was granted the steps).
  std::map<const void*, clouds::DensityFrame> densities;
  std::vector<uint32_t> steps(visible, 0);
  for (std::size_t i = 0; i < visible; ++i) {
    clouds::CloudInstance& cloud = *clouds[i].entry->instance;
    if (densities.contains(cloud.density())) continue;
    const uint64_t before = cloud.steps();
    densities.emplace(cloud.density(), cloud.addDensityPasses(graph, clouds[i].densitySeconds, grants[i].steps, quality.catchUpSteps));
    steps[i] = static_cast<uint32_t>(cloud.steps() - before);
  }

  clouds::api::FrameClouds frame;
  frame.visible.resize(visible);
  auto lightOf = [&](std::size_t c) {
    auto found = frame.lights.find(clouds[c].id);
    if (found == frame.lights.end())
      found = frame.lights.emplace(clouds[c].id, clouds[c].entry->instance->light().importImage(graph)).first;
    return found->second;
  };
  for (std::size_t i : order) {
    clouds::CloudInstance& cloud = *clouds[i].entry->instance;
    const uint64_t lightsBefore = cloud.lightUpdates();
    std::optional<clouds::CloudLight::Sunlit> sunlit;
    std::vector<clouds::ShadowCaster> shadow;
    if (!cloud.light().lit() || grants[i].light)  // it may sweep: the shadow it sweeps through
      for (std::size_t c : casters[i]) shadow.push_back({lightOf(c), boxes[c].min, boxes[c].size});
    if (!shadow.empty()) {
      const clouds::GridSize& cells = cloud.light().size();
      const glm::dvec3 cellMetres = boxes[i].size / glm::dvec3(cells.x, cells.y, cells.z);
      const clouds::ShadowMapFrame map =
          clouds::sunlitFrame(boxes[i], view.sunDirection, 0.5 * std::min({cellMetres.x, cellMetres.y, cellMetres.z}));
      const std::string name = "cloud " + std::to_string(clouds[i].id) + " sunlit map";
      const engine::ImageHandle target =
          graph.createImage(name, engine::ImageDesc::image2D(map.texels, map.texels, clouds::CloudShadowPass::kFormat));
      sunlit = {shadows->add(graph, name, target, shadow, map, view.sunDirection), map.worldToMap};
    }
    cloud.setShadowing(sunlitVersion(casters[i], clouds));  // the lights above as this frame leaves them
    // The frame's second call (record() after recordShadows) runs no light work but a first light.
    using Allow = clouds::CloudLight::Allow;
    const Allow allow = !work || grants[i].lightPaused ? Allow::SampleOnly : grants[i].light ? Allow::Update : Allow::Continue;
    frame.visible[i] =
        cloud.addPasses(graph, clouds[i].seconds, frameSeconds, view.sunDirection, densities.at(cloud.density()), allow, sunlit);
    frame.lights.emplace(clouds[i].id, frame.visible[i].light);
    if (!work) continue;
    const auto lights = static_cast<uint32_t>(cloud.lightUpdates() - lightsBefore);
    // Deferred: due work left for later. Waiting (what raises an item's priority): due and none of it ran.
    clouds::api::CloudEntry& entry = *clouds[i].entry;
    entry.stepsWaited = demands[i].steps > 0 && steps[i] == 0 ? entry.stepsWaited + 1 : 0;
    entry.lightWaited = demands[i].light && lights == 0 ? entry.lightWaited + 1 : 0;
    lastStats.deferred += grants[i].steps < demands[i].steps || (demands[i].light && lights == 0);
    lastStats.caSteps += steps[i];
    lastStats.lightUpdates += lights;
    lastStats.shadowedLights += lights > 0 && sunlit.has_value();
    // A light's work this frame: an update whole, or a share of a spread one (begun, going on or ending).
    const bool lightWork = lights > 0 || (!grants[i].lightPaused && (demands[i].lightContinuing || cloud.light().updating()));
    lastStats.estimatedUpdateMs += steps[i] * demands[i].stepMs + (lightWork ? demands[i].lightMs : 0.0);
  }
  if (work && (castsShadows || quality.interCloudShadows))
    lastStats.lightUpdates += lightOneOutOfView(graph, view, quality, frameSeconds, neverLit, densities, frame);
  std::vector<clouds::api::VisibleCloud> drawn;
  for (std::size_t i = 0; i < visible; ++i) drawn.push_back({clouds[i].id, clouds[i].entry->instance.get()});
  useTinyAtlas(graph, viewProjection, drawn, frame);
  return frame;
}

}  // namespace vkclouds
