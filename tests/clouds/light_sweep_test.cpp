// Both light-volume kernels (rays, one slice per dispatch) against their CPU
// references: grids that are no multiple of a ray tile, suns along an axis,
// on a diagonal (steps of exactly 1) and in between; and the visibility the
// escape model adds as the third channel, keeping the other three.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/gpu/barriers.h"
#include "modules/clouds/light/light_gpu.h"
#include "modules/clouds/light/owned_light_target.h"
#include "modules/clouds/render/cloud_orientation.h"
#include "modules/clouds/render/static_density.h"
#include "shared/cloud_render_interface.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

using engine::testing::GpuTest;

std::vector<float> lumpyDensity(const GridSize& size) {
  std::vector<float> density(size.voxels());
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / glm::dvec3(size.x, size.y, size.z) - 0.5;
        const double lumps = 0.6 + 0.4 * std::sin(19.0 * p.x + 3.0 * p.z) * std::cos(11.0 * p.y);
        density[size.index(x, y, z)] = static_cast<float>(std::exp(-glm::dot(p, p) / 0.05) * lumps);
      }
  return density;
}

glm::dvec3 sunAt(double azimuthDegrees, double elevationDegrees) {
  const double az = glm::radians(azimuthDegrees), el = glm::radians(elevationDegrees);
  return {std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az)};
}

class LightSweepTest : public GpuTest {
 protected:
  // The light texels the GPU sweeps (light, own share, then two zeros, per cell).
  std::vector<float> sweep(const StaticDensity& density, const LightSweepParams& params) {
    OwnedLightTarget light(context(), params.lightSize, "test light");
    context().submitAndWait([&](VkCommandBuffer cmd) { kernel_.record(cmd, density.pairImage().view(), light.target(), params); });
    return light.read(params.method);
  }
  void expectMatchesCpu(const GridSize& grid, const glm::dvec3& box);
  LightSweepKernel kernel_{context()};
};

TEST_F(LightSweepTest, BothMethodsMatchTheirCpuReference) {
  // A cube (its diagonals are exact ties between axes, steps of exactly 1) and a box no multiple of a ray tile.
  expectMatchesCpu({32, 32, 32}, glm::dvec3(1000.0));
  expectMatchesCpu({37, 21, 29}, glm::dvec3(900.0, 500.0, 700.0));
}

void LightSweepTest::expectMatchesCpu(const GridSize& grid, const glm::dvec3& box) {
  const std::vector<float> values = lumpyDensity(grid);
  const StaticDensity density(context(), grid, values, "test");
  Scattering scattering;
  scattering.extinction = 0.03;
  scattering.multiple = MultipleScattering::octavesModel();  // Harris's forward scattering on (the escape model's is off)
  // Along y, along -x, a diagonal of the box's cells, just off it, and between.
  const glm::dvec3 diagonal = glm::normalize(glm::dvec3(-1.0, 1.0, 0.0) * box);
  for (const glm::dvec3 sun : {glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), diagonal, glm::normalize(diagonal + glm::dvec3(0, 0, 1e-5)),
                               sunAt(45.0, 35.0), sunAt(200.0, 12.0), sunAt(-60.0, -20.0)})
    for (const LightSweepMethod method : {LightSweepMethod::Rays, LightSweepMethod::PerSlice}) {
      LightSweepParams params{grid, box, sun, scattering, 1.0f};
      params.method = method;
      const std::vector<float> gpu = sweep(density, params);
      const std::vector<double> cpu = lightVolumeCpu(values, grid, grid, box, sun, scattering, fullSun, 0, method);
      double worst = 0.0;
      for (std::size_t i = 0; i < cpu.size(); ++i)  // both lights
        worst = std::max({worst, std::abs(cpu[i] - gpu[4 * i]), std::abs(cpu[i] - gpu[4 * i + 1])});
      EXPECT_LT(worst, 2e-4) << (method == LightSweepMethod::Rays ? "rays" : "per slice") << ", grid " << grid.x << "x" << grid.y
                             << "x" << grid.z << ", sun " << sun.x << ", " << sun.y << ", " << sun.z;
    }
}

// A spread update records the rays through a range of steps a frame, each ray's light carried from one range to
// the next: the ranges together are the whole sweep, bit for bit, an empty range included.
TEST_F(LightSweepTest, RaysRecordedInRangesOfStepsMakeTheWholeSweep) {
  const GridSize grid{37, 21, 29};
  const std::vector<float> values = lumpyDensity(grid);
  const StaticDensity density(context(), grid, values, "test");
  for (const glm::dvec3& sun : {sunAt(200.0, 12.0), sunAt(30.0, 70.0)}) {
    LightSweepParams params{grid, glm::dvec3(900.0, 500.0, 700.0), sun, Scattering{}, 1.0f};
    const uint32_t steps = LightSweepKernel::raySteps(params);
    ASSERT_GE(steps, 12u);
    const std::vector<float> whole = sweep(density, params);
    OwnedLightTarget ranges(context(), params.lightSize, "test ranges");
    context().submitAndWait([&](VkCommandBuffer cmd) {
      const uint32_t bounds[] = {0u, 5u, 5u, 11u, steps};
      for (int r = 0; r < 4; ++r) {
        LightSweepParams p = params;
        p.steps = {bounds[r], bounds[r + 1]};
        kernel_.record(cmd, density.pairImage().view(), ranges.target(), p);
        engine::computeToComputeBarrier(context().vk(), cmd);  // the next range reads the carried light
      }
    });
    EXPECT_EQ(ranges.read(LightSweepMethod::Rays), whole) << "sun " << sun.x << ", " << sun.y << ", " << sun.z;
    params.steps = {0u, 5u};
    LightTarget noCarry = ranges.target();
    noCarry.carry = VK_NULL_HANDLE;
    context().submitAndWait([&](VkCommandBuffer cmd) {
      EXPECT_THROW(kernel_.record(cmd, density.pairImage().view(), noCarry, params), std::invalid_argument);
    });
  }
}

TEST_F(LightSweepTest, TheVisibilityMatchesItsCpuReferenceKeepsTheSweptLightsAndAddsTheLogOfTheLight) {
  const GridSize grid{37, 21, 29};
  const glm::dvec3 box(900.0, 500.0, 700.0);
  const std::vector<float> values = lumpyDensity(grid);
  const StaticDensity density(context(), grid, values, "test");
  for (const uint32_t orientation : {0u, 5u}) {  // as stored, and turned a quarter and mirrored
    const GridSize light = lightGridSize(orientedGrid(grid, orientation), 0.5);
    LightSweepParams params{light, box, sunAt(45.0, 35.0), Scattering{}, 1.0f};
    params.scattering.extinction = 0.03;
    params.orientation = orientation;
    OwnedLightTarget target(context(), light, "test light");
    context().submitAndWait([&](VkCommandBuffer cmd) { kernel_.record(cmd, density.pairImage().view(), target.target(), params); });
    const std::vector<float> swept = target.read(LightSweepMethod::Rays);
    const VisibilityScratch scratch(context(), light, "test visibility scratch");
    context().submitAndWait([&](VkCommandBuffer cmd) {
      kernel_.visibility().record(cmd, density.pairImage().view(), target.target().image, scratch, light, box, 0.03, 1.0f,
                                  orientation);
    });
    const std::vector<float> gpu = target.read(LightSweepMethod::Rays);
    const std::vector<double> cpu = visibilityVolumeCpu(values, grid, light, box, 0.03, orientation);
    double worst = 0.0, lowest = 1.0;
    for (std::size_t i = 0; i < cpu.size(); ++i) {
      worst = std::max(worst, std::abs(cpu[i] - gpu[4 * i + 2]));
      lowest = std::min(lowest, cpu[i]);
      for (int c : {0, 1}) ASSERT_EQ(gpu[4 * i + c], swept[4 * i + c]) << "channel " << c << " of cell " << i;
      ASSERT_NEAR(gpu[4 * i + 3], std::log2(std::max(swept[4 * i], shared::kMinLight)), 1e-5) << "log2 of the light, cell " << i;
    }
    EXPECT_LT(worst, 1e-5) << "orientation " << orientation;
    EXPECT_LT(lowest, 0.5) << "the density should hide part of the sky somewhere";
  }
}

}  // namespace
}  // namespace clouds
