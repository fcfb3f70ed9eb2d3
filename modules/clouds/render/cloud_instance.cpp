#include "modules/clouds/render/cloud_instance.h"

#include "modules/clouds/sim/ca_io.h"

namespace clouds {

CloudFrame cloudFrameOf(const DensityFrame& density, const glm::dvec3& boxMin, const glm::dvec3& boxSize,
                        const GridSize& grid, const Scattering& scattering) {
  CloudFrame frame;
  frame.pairs = density.pairs;
  frame.blend = density.blend;
  frame.support = density.support;
  frame.bricks = density.supportGrid.bricks;
  frame.boxMin = boxMin;
  frame.boxSize = boxSize;
  const glm::dvec3 voxel = boxSize / glm::dvec3(grid.x, grid.y, grid.z);
  frame.contentMin = boxMin + glm::dvec3(density.content.min) * voxel;
  frame.contentSize = density.content.empty() ? glm::dvec3(0.0) : glm::dvec3(density.content.max - density.content.min) * voxel;
  frame.grid = grid;
  frame.scattering = scattering;
  return frame;
}

CloudInstance::CloudInstance(engine::GpuContext& context, const CloudPipelines& pipelines,
                             const CloudDescription& description, const CloudQuality& quality, std::string name)
    : description_(description) {
  if (description.densityFile) {
    const std::vector<float> density = loadDensity(*description.densityFile, grid_);
    static_ = std::make_unique<StaticDensity>(context, grid_, density, name);
  } else {
    SimulationSettings settings = description.simulation;
    if (!description.densityRadiusGiven) settings.densityRadius = quality.densityRadius;
    grid_ = settings.ca.size;
    simulation_ = std::make_unique<CloudSimulation>(context, pipelines.simulation, settings, name);
    if (settings.dynamics && description.warmUpSteps > 0) simulation_->runSteps(description.warmUpSteps);
  }
  light_ = std::make_unique<CloudLight>(context, pipelines.light, grid_,
                                        LightSettings{quality.lightScale, quality.lightUpdateInterval}, name);
}

CloudFrame CloudInstance::addPasses(engine::RenderGraph& graph, double seconds, const glm::dvec3& sunDirection) {
  const DensityFrame density = simulation_ ? simulation_->addFramePasses(graph, seconds) : static_->addPasses(graph);
  const uint64_t steps = simulation_ ? simulation_->steps() : 0;
  const bool changed = steps != lastSteps_ || density.blend != lastBlend_;
  lastSteps_ = steps;
  lastBlend_ = density.blend;

  CloudFrame frame = cloudFrameOf(density, description_.placement.boxMin(seconds), description_.placement.size, grid_,
                                  description_.scattering);
  frame.light = light_->addPasses(graph, {density.pairs, density.blend, changed, frame.boxSize, sunDirection,
                                          frame.scattering, seconds});
  return frame;
}

}  // namespace clouds
