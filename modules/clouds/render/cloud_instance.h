#pragma once
// One cloud in the sky: its density (a simulation, or a static volume), its
// light volume, where it is and how it scatters. Each frame it adds the
// passes it needs (none for a static cloud under a still sun) and says what
// the ray march samples.
#include <memory>
#include <optional>
#include <string>

#include "modules/clouds/cloud_description.h"
#include "modules/clouds/light/cloud_light.h"
#include "modules/clouds/render/cloud_quality.h"
#include "modules/clouds/render/cloud_schedule.h"
#include "modules/clouds/render/static_density.h"

namespace clouds {

// The pipelines every cloud shares.
struct CloudPipelines {
  explicit CloudPipelines(engine::GpuContext& context) : simulation(context), light(context) {}
  CloudKernels simulation;
  LightSweepKernel light;
};

// What the ray march needs of one cloud this frame.
struct CloudFrame {
  engine::ImageHandle pairs;
  engine::ImageHandle light;
  engine::ImageHandle skyOrders;  // the orders model's (CloudLight::Images::sky): the light again in the others
  engine::TexelBufferHandle support;  // empty-space flags (density_support.h) and the view the march reads them through
  GridSize bricks;
  float blend = 1.0f;
  glm::dvec3 boxMin{0.0};
  glm::dvec3 boxSize{1.0};
  // The part of the box where the density can ever be non-zero (content_bounds.h):
  // the pixels it covers are the only ones the clouds change.
  glm::dvec3 contentMin{0.0};
  glm::dvec3 contentSize{0.0};
  GridSize grid;            // the density's cells along the world's axes (cloud_orientation.h)
  uint32_t orientation = 0;  // of the density in the box
  Scattering scattering;
  double lod = 1.0;  // level of detail: the share of the quality's march samples this cloud takes
  GridSize lightCells;  // of its light volume
  // Where the atlas holds this frame's coarse copy of it (tiny_cloud_atlas.h), if it is drawn from there: the slot's
  // first texel and, in w, its light's texels (shared::slotLightCells).
  std::optional<glm::uvec4> tinySlot;
};

// A CloudFrame of `density` (of `grid`, turned by `orientation`) in the box at `boxMin`, everything but the light.
CloudFrame cloudFrameOf(const DensityFrame& density, const glm::dvec3& boxMin, const glm::dvec3& boxSize,
                        const GridSize& grid, uint32_t orientation, const Scattering& scattering);

class CloudInstance {
 public:
  // Simulates `description` (or shows its static density); `quality` gives the
  // light resolution and update interval, and the density radius unless the
  // description sets one. `clockPhase` (in [0, 1)) is where in a CA step the
  // cloud's clock starts: clouds of one rate with different phases step on
  // different frames.
  CloudInstance(engine::GpuContext& context, const CloudPipelines& pipelines, const CloudDescription& description,
                const CloudQuality& quality, std::string name, double clockPhase = 0.0);
  // Another cloud of `source`'s density (the same simulation, stepped once for
  // both) at `placement`, with `source`'s optics and a light volume of its own.
  CloudInstance(const CloudInstance& source, const CloudPlacement& placement, const CloudQuality& quality, std::string name);

  // Clouds that draw one density share it: the simulation (or static volume) they both show.
  const void* density() const { return simulation_ ? static_cast<const void*>(simulation_.get()) : static_.get(); }
  // This frame's density at `seconds` of the density's own clock (at most `maxSteps` CA steps; see
  // CloudSimulation::addFramePasses), once a frame for all the clouds that share it.
  DensityFrame addDensityPasses(engine::RenderGraph& graph, double seconds, uint32_t maxSteps, uint32_t maxLag);
  // The rest of this frame for a density already added: the light (as far as `allow` lets it, CloudLight::Allow)
  // and what the march samples. `seconds` is the cloud's own clock (its drift, its light's update interval);
  // `frameSeconds` the frame's length (0 while the time stands still). `sunlit`: the shadow of the clouds between
  // this one and the sun, if any, for a light sweep.
  CloudFrame addPasses(engine::RenderGraph& graph, double seconds, double frameSeconds, const glm::dvec3& sunDirection,
                       const DensityFrame& density, CloudLight::Allow allow, const std::optional<CloudLight::Sunlit>& sunlit = {});

  // What addPasses would run at `seconds` (`densitySeconds` on the density's clock) without limits (the priority is
  // the caller's).
  WorkDemand demand(double seconds, double densitySeconds, const glm::dvec3& sunDirection, uint32_t maxLag) const;
  // The box at `seconds` (it drifts).
  glm::dvec3 boxMin(double seconds) const { return description_.placement.boxMin(seconds - placementTime_); }
  const glm::dvec3& boxSize() const { return description_.placement.size; }
  // This frame's level of detail in (0, 1] (1: full): scales the march's
  // samples and divides the light's update rate; below 1/2 the light volume
  // is half as fine on each axis where that keeps 8 cells a side (switching
  // at 0.45 and back at 0.55, so a cloud at the threshold does not switch
  // every frame), decided only where `mayChangeLight` (once a frame). Set
  // before demand() and addPasses(). Returns the old light when it made a new
  // one (frames in flight may still read it), else null.
  std::unique_ptr<CloudLight> setLevelOfDetail(double lod, const CloudQuality& quality, bool mayChangeLight);
  double levelOfDetail() const { return lod_; }
  // What shadows the cloud this frame (CloudLight::Inputs::sunlitVersion; 0: nothing). Set before demand() and addPasses().
  void setShadowing(uint64_t sunlitVersion) { sunlitVersion_ = sunlitVersion; }
  // Work done since creation.
  uint64_t steps() const { return simulation_ ? simulation_->steps() : 0; }
  uint64_t lightUpdates() const { return earlierSweeps_ + light_->sweeps(); }

  // The box is at `placement.center` at time `seconds` and drifts on from there. A new orientation that
  // swaps the grid's x and z, or a new size that changes the light's resolution (lightScale), makes a new light
  // volume (lit on the next frame): the old one is returned, as rebuildLight does; else null.
  std::unique_ptr<CloudLight> setPlacement(const CloudPlacement& placement, double seconds, const CloudQuality& quality);
  // The simulation it shows from now on (Context::setSimulation hands every cloud that shows the old one its
  // continuation, CloudSimulation::continued); returns the old one, which frames in flight may still use.
  std::shared_ptr<CloudSimulation> showSimulation(std::shared_ptr<CloudSimulation> next);
  CloudSimulation* simulation() const { return simulation_.get(); }
  // New optics: the next frame lights the cloud again. A new extinction that changes the light's resolution
  // (lightScale) makes a new light volume: the old one is returned, as rebuildLight does; else null.
  std::unique_ptr<CloudLight> setScattering(const Scattering& scattering, const CloudQuality& quality);
  // A light volume of the quality's resolution for this cloud (lightScale; halved for a coarse level of
  // detail) and update interval (lit on the next frame). Returns the old one,
  // which frames in flight may still read.
  std::unique_ptr<CloudLight> rebuildLight(const CloudQuality& quality);

  CloudLight& light() { return *light_; }
  // The light's resolution scale before the level of detail: the quality's, coarsened for a large grid
  // (lightScaleFor, CloudQuality::lightCellDepth).
  double lightScale(const CloudQuality& quality) const;
  const GridSize& grid() const { return grid_; }
  const CloudDescription& description() const { return description_; }

 private:
  engine::GpuContext& context_;
  const CloudPipelines& pipelines_;
  std::string name_;
  CloudDescription description_;
  double placementTime_ = 0.0;  // the cloud's clock when description_.placement was set
  GridSize grid_;
  std::shared_ptr<CloudSimulation> simulation_;  // shared with the clouds instanced from this one
  std::shared_ptr<StaticDensity> static_;
  std::unique_ptr<CloudLight> light_;
  // The light's inputs at `seconds` but the density, which addPasses fills in.
  CloudLight::Inputs lightInputs(double seconds, const glm::dvec3& sunDirection, bool densityChanged) const;
  // What its light updates run besides the rays (their cost): the escape and orders models' visibility passes,
  // and the orders model's iterations an update.
  bool escapeModel() const { return description_.scattering.multiple.escapes(); }
  uint32_t orderIterations(unsigned perUpdate) const {
    return description_.scattering.multiple.model == ScatteringModel::Orders ? perUpdate : 0u;
  }
  double lod_ = 1.0;
  bool coarseLight_ = false;    // the light volume at half the quality's resolution (a small cloud on screen)
  double lightScale_ = 0.0;     // lightScale() when the light volume was made
  double lightDensityCost_ = 1.0;  // lightDensityCost of the density and the light volume made (fixed until the next)
  uint64_t earlierSweeps_ = 0;  // of the light volumes it replaced
  uint64_t sunlitVersion_ = 0;
  uint64_t lastSteps_ = ~0ull;
  float lastBlend_ = -1.0f;
};

}  // namespace clouds
