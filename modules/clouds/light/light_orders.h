#pragma once
// The orders model's multiple scattering (scattering.h): light that travels
// around a cloud, not only along the line to the sun. On the light grid the
// sun's light scattered once is a source J = albedo L / 4 pi (isotropic; L
// the light the march lights with); a cell's centre receives, along each of
// the six axis directions, what came in through the cells before it, each
// letting its transmittance along the axis through and adding its own source
// times one minus that (the recurrence the visibility walks). The mean over
// the six is the next order's light arriving at the cell, and that times the
// albedo its source. The orders past the first, summed, are the fixed point
//   X = A(J + albedo X).
// A plain iteration (X <- A(J + albedo X)) moves one order on and converges
// slowly (at albedo 0.95 an order keeps most of the last), so each moves X
// kOrdersOverRelaxation times as far (and keeps it at 0 or more), X is kept
// from one update to the next, and an update takes a few iterations on from
// where the last left it (the density changes little between updates); a
// first light and an edit take kFirstLightOrders. The light therefore depends on the updates before
// it, not only on its inputs, as a temporal accumulation does on the frames
// before it. The march adds ordersWeight times X, isotropically.
// The sky's light goes the same way (the same iterations, beside the sun's): per unit sky radiance a cell receives
// its visibility V once scattered, so J_sky = albedo V, and the march lights by the sky with V + X_sky (no weight:
// fitted, it is 1.004; docs/reference.md) in place of the escape model's V + (1 - V) V^(beta kappa).
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/buffer.h"
#include "engine/gpu/pipeline.h"
#include "modules/clouds/light/light_visibility.h"
#include "modules/clouds/light/scattering.h"

namespace clouds {

// The sky's scattering orders X_sky a light cell, per unit sky radiance (the image the march samples beside the light).
inline constexpr VkFormat kSkyOrdersFormat = VK_FORMAT_R32_SFLOAT;

// The iterations of a first light, from X = 0: 1-5% short of the fixed point where the density is, on the scene
// set's clouds (docs/clouds_rendering.md, "Multiple scattering").
inline constexpr uint32_t kFirstLightOrders = 20;
// ... unless they would cost more than this (estimated GPU ms on lavapipe, ordersIterationMs): a large cloud's first
// light takes as many as fit, and converges over its next updates (a 128^3 light, 61 ms an iteration, takes one).
inline constexpr double kFirstLightOrdersMs = 50.0;

// What an iteration costs on lavapipe, estimated: three dispatches and 15 ns a light cell at a 32^3 light, rising to
// 29 ns at 128^3 (its buffers outgrow the caches), against the rays' 25 ns (WorkCost): measured in the same runs, an
// iteration took 0.7x the rays at 32^3 and 1.15-1.2x at 128^3 (sky_scene --light-frames 1 --light-interval 0,
// 2026-12-24 late, after its reads of earlier dispatches moved to a texel view, light_orders.comp.glsl). A spread
// update shares its frames out by these estimates (CloudLight::plannedStages).
double ordersIterationMs(const GridSize& lightSize);
// The iterations a first light or an edit takes with `perUpdate` an update: kFirstLightOrders, at most what fits in
// kFirstLightOrdersMs, at least perUpdate.
uint32_t firstLightOrders(const GridSize& lightSize, uint32_t perUpdate);

// The CPU reference, in double precision: `iterations` of X from `start` (empty: 0) on the light grid, `rho` the
// density at the cells' centres (lightCellDensities), `light` the light L there.
std::vector<double> scatteringOrdersCpu(const std::vector<double>& rho, const std::vector<double>& light, const GridSize& lightSize,
                                        const glm::dvec3& boxSize, double extinction, double albedo, uint32_t iterations,
                                        std::vector<double> start = {});
// The sky's: the same iterations, with the visibility V (visibilityVolumeCpu) as the light arriving once, per unit sky
// radiance (J_sky = albedo V, where the sun's is albedo L / 4 pi).
std::vector<double> skyOrdersCpu(const std::vector<double>& rho, const std::vector<double>& visibility, const GridSize& lightSize,
                                 const glm::dvec3& boxSize, double extinction, double albedo, uint32_t iterations,
                                 std::vector<double> start = {});

// A first light's X as the GPU leaves it (firstLightOrders iterations from 0, one an update) for a density of `densitySize` (as
// lightCellDensities takes it) under `light`; empty but in the orders model (what CpuCloud::orders holds).
std::vector<double> firstLightOrdersCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                        const glm::dvec3& boxSize, const Scattering& scattering, const std::vector<double>& light,
                                        uint32_t orientation = 0);
// The sky's X of the same first light, `visibility` the light cells' (what CpuCloud::skyOrders holds).
std::vector<double> firstLightSkyOrdersCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                           const glm::dvec3& boxSize, const Scattering& scattering,
                                           const std::vector<double>& visibility, uint32_t orientation = 0);

// The sun's and the sky's X and an iteration's running sums per light cell (four floats), kept across updates: the
// warm start. Zero until a first light's first iteration, which does not read it. The passes read it through an
// RGBA32F texel view as well as a storage buffer (light_orders.comp.glsl), so the render graph's access to it is
// ComputeSampledStorageReadWrite.
class OrdersBuffer {
 public:
  OrdersBuffer(engine::GpuContext& context, const GridSize& lightSize, const std::string& name);
  const engine::Buffer& buffer() const { return buffer_; }
  VkBufferView texels() const { return texels_.get(); }

 private:
  engine::Buffer buffer_;
  engine::DeviceHandle<VkBufferView> texels_;
};

// What each axis pass of an iteration costs against their mean. A column's cells lie side by side in the x pass, a
// row apart in the y pass and a plane apart in the z pass, which also writes the images: at a 128^3 light the passes
// took 18-20, 28-36 and 36-39 ms (sky_scene --light-frames 1 with one axis pass recorded at a time, 2026-12-24).
inline constexpr std::array<double, 3> kOrdersPassWeights = {0.6, 1.05, 1.35};

class LightOrdersKernel {
 public:
  explicit LightOrdersKernel(engine::GpuContext& context);
  // Passes [first, first + count) of `iterations` iterations, three each (x, y, z) with barriers between them,
  // after the visibility's passes left the density, the light and the visibility in `scratch`; each z pass writes
  // the sun's X into the first channel of `lightImage` (RGBA32F, STORAGE, in GENERAL), keeping the others, and the
  // sky's into `skyImage` (kSkyOrdersFormat, STORAGE, in GENERAL). `fresh`: the first iteration starts from X = 0
  // (a first light), whatever the buffer holds.
  static constexpr uint32_t kPassesPerIteration = 3;
  struct Params {
    GridSize lightSize;
    glm::dvec3 boxSize{1.0};
    double extinction = 0.0, albedo = 0.0;
    bool fresh = false;
  };
  // `first` and `count` count units: the iterations' passes in turn, each in its `parts`.
  void record(VkCommandBuffer cmd, VkImageView lightImage, VkImageView skyImage, const VisibilityScratch& scratch,
              const OrdersBuffer& orders, const Params& params, uint32_t first, uint32_t count, const ColumnParts& parts = {}) const;

 private:
  engine::Pipeline passes_[kPassesPerIteration];  // along x, y, z
};

}  // namespace clouds
