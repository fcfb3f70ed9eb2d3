#include "modules/clouds/render/cloud_instance.h"

#include <algorithm>
#include <utility>

#include "modules/clouds/render/cloud_orientation.h"

namespace clouds {

CloudFrame cloudFrameOf(const DensityFrame& density, const glm::dvec3& boxMin, const glm::dvec3& boxSize,
                        const GridSize& grid, uint32_t orientation, const Scattering& scattering) {
  CloudFrame frame;
  frame.pairs = density.pairs;
  frame.blend = density.blend;
  frame.support = density.support;
  frame.bricks = density.supportGrid.bricks;
  frame.boxMin = boxMin;
  frame.boxSize = boxSize;
  // The content's corners, in the density's coordinates, as a box along the world's axes.
  const glm::dvec3 cells(grid.x, grid.y, grid.z);
  const glm::dvec3 a = worldCoordinates(glm::dvec3(density.content.min) / cells, orientation);
  const glm::dvec3 b = worldCoordinates(glm::dvec3(density.content.max) / cells, orientation);
  frame.contentMin = boxMin + glm::min(a, b) * boxSize;
  frame.contentSize = density.content.empty() ? glm::dvec3(0.0) : glm::abs(b - a) * boxSize;
  frame.grid = orientedGrid(grid, orientation);
  frame.orientation = orientation;
  frame.scattering = scattering;
  return frame;
}

CloudInstance::CloudInstance(engine::GpuContext& context, const CloudPipelines& pipelines,
                             const CloudDescription& description, const CloudQuality& quality, std::string name, double clockPhase)
    : context_(context), pipelines_(pipelines), name_(std::move(name)), description_(description) {
  if (description.staticDensity) {
    grid_ = description.staticDensity->grid;
    static_ = std::make_shared<StaticDensity>(context, grid_, description.staticDensity->values, name_);
  } else {
    SimulationSettings settings = description.simulation;
    if (!description.densityRadiusGiven) settings.densityRadius = quality.densityRadius;
    settings.clockPhase = clockPhase;
    grid_ = settings.ca.size;
    simulation_ = std::make_shared<CloudSimulation>(context, pipelines.simulation, settings, name_);
    // A frozen cloud (dynamics off) is warmed up too: it opens formed and stays so.
    if (description.warmUpSteps > 0) simulation_->runSteps(description.warmUpSteps);
  }
  rebuildLight(quality);  // the first light: nothing to keep
}

CloudInstance::CloudInstance(const CloudInstance& source, const CloudPlacement& placement, const CloudQuality& quality,
                             std::string name)
    : context_(source.context_),
      pipelines_(source.pipelines_),
      name_(std::move(name)),
      description_(source.description_),
      grid_(source.grid_),
      simulation_(source.simulation_),
      static_(source.static_) {
  description_.placement = placement;
  rebuildLight(quality);
}

std::unique_ptr<CloudLight> CloudInstance::setPlacement(const CloudPlacement& placement, double seconds,
                                                        const CloudQuality& quality) {
  const bool turned = orientedGrid(grid_, placement.orientation) != orientedGrid(grid_, description_.placement.orientation);
  description_.placement = placement;
  placementTime_ = seconds;
  // The light volume lies along the world's axes; a new box size may change its resolution (lightScaleFor).
  return turned || lightScale(quality) != lightScale_ ? rebuildLight(quality) : nullptr;
}

std::shared_ptr<CloudSimulation> CloudInstance::showSimulation(std::shared_ptr<CloudSimulation> next) {
  description_.simulation = next->settings();
  std::swap(simulation_, next);
  return next;
}

std::unique_ptr<CloudLight> CloudInstance::setScattering(const Scattering& scattering, const CloudQuality& quality) {
  description_.scattering = scattering;  // the light sees the optics change and sweeps again
  return lightScale(quality) != lightScale_ ? rebuildLight(quality) : nullptr;  // a new extinction, a new resolution
}

double CloudInstance::lightScale(const CloudQuality& quality) const {
  return lightScaleFor(orientedGrid(grid_, description_.placement.orientation), description_.placement.size,
                       description_.scattering.extinction, quality.lightScale, quality.lightCellDepth);
}

std::unique_ptr<CloudLight> CloudInstance::setLevelOfDetail(double lod, const CloudQuality& quality, bool mayChangeLight) {
  lod_ = lod;
  if (!mayChangeLight) return nullptr;
  // Only where the coarse volume keeps 8 cells a side: coarser ones blur a small cloud's light visibly.
  const GridSize halved = lightGridSize(grid_, lightScale(quality) * 0.5);
  const bool coarse = std::min({halved.x, halved.y, halved.z}) >= 8 && (coarseLight_ ? lod < 0.55 : lod < 0.45);
  if (coarse == coarseLight_) return nullptr;
  coarseLight_ = coarse;
  return rebuildLight(quality);
}

std::unique_ptr<CloudLight> CloudInstance::rebuildLight(const CloudQuality& quality) {
  lightScale_ = lightScale(quality);
  const double scale = lightScale_ * (coarseLight_ ? 0.5 : 1.0);
  const GridSize grid = orientedGrid(grid_, description_.placement.orientation);
  const GridSize cells = lightGridSize(grid, scale);
  const uint32_t iterations = orderIterations(quality.scatteringOrders);
  lightDensityCost_ = lightDensityCost(grid, cells);
  const uint32_t frames = lightUpdateFramesFor(quality.lightUpdateFrames, cells, escapeModel(), quality.updateBudgetMs,
                                               quality.lightSweep, iterations, lightDensityCost_);
  LightSettings settings{scale, quality.lightUpdateInterval, quality.lightSweep, frames, quality.scatteringOrders};
  settings.costs = lightPassEstimates(cells, escapeModel(), iterations, lightDensityCost_);
  auto light = std::make_unique<CloudLight>(context_, pipelines_.light, grid, settings, name_);
  if (light_) earlierSweeps_ += light_->sweeps();
  std::swap(light, light_);
  return light;
}

CloudLight::Inputs CloudInstance::lightInputs(double seconds, const glm::dvec3& sunDirection, bool densityChanged) const {
  CloudLight::Inputs inputs;
  inputs.densityChanged = densityChanged;
  inputs.boxSize = description_.placement.size;
  inputs.sunDirection = sunDirection;
  inputs.scattering = description_.scattering;
  inputs.seconds = seconds;
  inputs.intervalScale = 1.0 / lod_;
  inputs.boxMin = boxMin(seconds);
  inputs.orientation = description_.placement.orientation;
  inputs.sunlitVersion = sunlitVersion_;
  return inputs;
}

WorkDemand CloudInstance::demand(double seconds, double densitySeconds, const glm::dvec3& sunDirection, uint32_t maxLag) const {
  WorkDemand d;
  d.steps = simulation_ ? simulation_->stepsDue(densitySeconds, maxLag) : 0;
  d.stepAhead = simulation_ && d.steps == 0 && simulation_->worksAhead(densitySeconds);
  d.stepMs = WorkCost::caStep(grid_);
  // As addPasses will judge it: a step, or the blend between the states moving (not while the clock stands still).
  const bool changing = simulation_ && (d.steps > 0 || simulation_->steps() != lastSteps_ ||
                                        simulation_->blendAt(densitySeconds) != lastBlend_);
  d.light = light_->needsUpdate(lightInputs(seconds, sunDirection, changing));
  d.lightRequired = !light_->lit();
  d.lightContinuing = light_->updating();
  // What it costs a frame.
  d.lightMs = WorkCost::lightUpdate(light_->size(), escapeModel(), light_->method(), orderIterations(light_->ordersPerUpdate()),
                                    lightDensityCost_) /
              light_->framesPerUpdate();
  return d;
}

DensityFrame CloudInstance::addDensityPasses(engine::RenderGraph& graph, double seconds, uint32_t maxSteps, uint32_t maxLag) {
  return simulation_ ? simulation_->addFramePasses(graph, seconds, maxSteps, maxLag) : static_->addPasses(graph);
}

CloudFrame CloudInstance::addPasses(engine::RenderGraph& graph, double seconds, double frameSeconds, const glm::dvec3& sunDirection,
                                    const DensityFrame& density, CloudLight::Allow allow,
                                    const std::optional<CloudLight::Sunlit>& sunlit) {
  const uint64_t steps = simulation_ ? simulation_->steps() : 0;
  const bool changed = steps != lastSteps_ || density.blend != lastBlend_;
  lastSteps_ = steps;
  lastBlend_ = density.blend;

  CloudFrame frame = cloudFrameOf(density, boxMin(seconds), description_.placement.size, grid_,
                                  description_.placement.orientation, description_.scattering);
  frame.lod = lod_;
  CloudLight::Inputs inputs = lightInputs(seconds, sunDirection, changed);
  inputs.densityPairs = density.pairs;
  inputs.densityBlend = density.blend;
  // The blend moves at the CA's rate while the clock runs (a frozen cloud's, or a paused clock's, stands still).
  inputs.frameSeconds = frameSeconds;
  const bool running = simulation_ && simulation_->settings().dynamics && frameSeconds > 0.0;
  inputs.blendPerSecond = running ? simulation_->settings().stepsPerSecond : 0.0;
  inputs.sunlit = sunlit;
  const CloudLight::Images light = light_->addPasses(graph, inputs, allow);
  frame.light = light.light;
  frame.skyOrders = light.sky;
  frame.lightCells = light_->size();
  return frame;
}

}  // namespace clouds
