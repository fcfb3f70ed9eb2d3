// The escape models' sun light at a march sample (sunLogLightCpu, the CPU twin
// of cloud_sun_step.glsl): the light volume's a step towards the sun (one
// light cell, two where the light is at half the density's resolution), and the
// density of that step at its own resolution. Checked against the
// exact transmittance towards the sun of a soft sphere lit obliquely through a
// light volume at half the density's resolution, as the medium preset has it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/render/raymarch_cpu.h"

namespace clouds {
namespace {

constexpr double kExtinction = 0.005;  // per metre: 3.6 optical depths from the sphere's surface to its centre

// A sphere of density 1 inside, falling to 0 over its outer 6% of the box (two cells).
CpuCloud softSphere(const GridSize& grid, const GridSize& lightGrid, const glm::dvec3& sun) {
  CpuCloud cloud;
  cloud.grid = grid;
  cloud.lightGrid = lightGrid;
  cloud.boxSize = glm::dvec3(2000.0);
  cloud.scattering.extinction = kExtinction;
  cloud.density.resize(grid.voxels());
  for (uint32_t z = 0; z < grid.z; ++z)
    for (uint32_t y = 0; y < grid.y; ++y)
      for (uint32_t x = 0; x < grid.x; ++x) {
        const glm::dvec3 uvw = (glm::dvec3(x, y, z) + 0.5) / glm::dvec3(grid.x, grid.y, grid.z);
        cloud.density[grid.index(x, y, z)] = static_cast<float>(std::clamp((0.36 - glm::length(uvw - 0.5)) / 0.06, 0.0, 1.0));
      }
  cloud.light = lightVolumeCpu(cloud.density, grid, lightGrid, cloud.boxSize, sun, cloud.scattering);
  return cloud;
}

// log2 of the transmittance from box point `uvw` to the sun, marched in steps of a sixth of a density cell.
double exactLogLight(const CpuCloud& cloud, const glm::dvec3& uvw, const glm::dvec3& sun) {
  const double step = cloud.boxSize.x / cloud.grid.x / 6.0;
  double depth = 0.0;
  for (glm::dvec3 p = uvw + 0.5 * step * sun / cloud.boxSize;
       glm::all(glm::greaterThanEqual(p, glm::dvec3(0.0))) && glm::all(glm::lessThanEqual(p, glm::dvec3(1.0)));
       p += step * sun / cloud.boxSize)
    depth += sampleDensity(cloud.density, cloud.grid, p) * step;
  return -kExtinction * depth * M_LOG2E;
}

TEST(SunStep, TakesTheSunlitSkinFromTheDensityNotTheLightsInterpolation) {
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.4, 0.85, 0.3));
  const CpuCloud cloud = softSphere({32, 32, 32}, {16, 16, 16}, sun);
  double stepped = 0.0, interpolated = 0.0, steppedBias = 0.0, interpolatedBias = 0.0;
  int points = 0;
  for (int z = 0; z < 24; ++z)
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x) {
        const glm::dvec3 uvw = (glm::dvec3(x, y, z) + 0.5) / 24.0;
        const double exact = exactLogLight(cloud, uvw, sun);
        // Where the march meets density and the sun still reaches (1% or more): the skin the eye sees.
        if (sampleDensity(cloud.density, cloud.grid, uvw) < 0.05 || exact < std::log2(0.01)) continue;
        const double step = sunLogLightCpu(cloud, uvw, sun) - exact;
        const double volume = sampleLight(cloud.light, cloud.lightGrid, uvw, true) - exact;
        stepped += std::abs(step);
        interpolated += std::abs(volume);
        steppedBias += step;
        interpolatedBias += volume;
        ++points;
      }
  ASSERT_GT(points, 500);
  stepped /= points;
  interpolated /= points;
  steppedBias /= points;
  interpolatedBias /= points;
  std::printf("log2 error of the sun's light over %d points, mean |error| / mean: a step towards the sun %.3f / %.3f, "
              "the light volume alone %.3f / %.3f\n", points, stepped, steppedBias, interpolated, interpolatedBias);
  // Measured 2026-12-25: 0.118 against 0.228 (0.165 with one light cell and its midpoint, 2026-12-24).
  EXPECT_LT(stepped, 0.6 * interpolated);
}

// Two light cells where a light cell spans two of the density's, one at the density's resolution and at a quarter,
// the density between sampled at the middles of the step's halves; outside the cloud the step adds no depth: above
// the sphere the light is 1.
TEST(SunStep, StepsTwoLightCellsWhereTheLightIsAtHalfResolutionAndAddsNothingOutsideTheCloud) {
  const glm::dvec3 sun(0.0, 1.0, 0.0), centre(0.5);
  for (const uint32_t lightCells : {4u, 8u, 16u}) {
    const CpuCloud cloud = softSphere({16, 16, 16}, {lightCells, lightCells, lightCells}, sun);
    const double step = lightCells == 8u ? 2.0 / 8.0 : 1.0 / lightCells;  // in box units: 500 m, 125 m, 500 m
    EXPECT_NEAR(sunLogLightCpu(cloud, glm::dvec3(0.5, 0.95, 0.5), sun), 0.0, 1e-12) << lightCells;
    const double between = 0.5 * (sampleDensity(cloud.density, cloud.grid, centre + glm::dvec3(0.0, 0.25 * step, 0.0)) +
                                  sampleDensity(cloud.density, cloud.grid, centre + glm::dvec3(0.0, 0.75 * step, 0.0)));
    EXPECT_NEAR(sunLogLightCpu(cloud, centre, sun),
                sampleLight(cloud.light, cloud.lightGrid, centre + glm::dvec3(0.0, step, 0.0), true) -
                    kExtinction * 2000.0 * step * between * M_LOG2E,
                1e-12)
        << lightCells;
  }
}

}  // namespace
}  // namespace clouds
