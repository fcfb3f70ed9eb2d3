// The lighting model on the CPU: the phase function at the extremes, and the
// light volume's bounds, extremes and sun directions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "modules/clouds/light/light_volume.h"
#include "shared/cloud_render_interface.h"

namespace clouds {
namespace {

const double kGs[] = {-1.0, -0.999, -0.5, 0.0, 0.3, 0.9, 0.999, 1.0};

// 2 pi times the integral of p(mu) over mu in [-1, 1], with points packed
// towards mu = +-1 where strong lobes peak.
double sphereIntegral(double g) {
  const int n = 400000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    // mu = sin(theta) for theta uniform in [-pi/2, pi/2]: dense near the poles.
    const double a = -M_PI / 2 + M_PI * i / n, b = -M_PI / 2 + M_PI * (i + 1) / n, mid = 0.5 * (a + b);
    sum += henyeyGreenstein(std::sin(mid), g) * std::cos(mid) * (b - a);
  }
  return 2.0 * M_PI * sum;
}

TEST(HenyeyGreenstein, FiniteEverywhereAndNormalisedWherePrecise) {
  for (double g : kGs) {
    for (int i = 0; i <= 200; ++i) {
      const double value = henyeyGreenstein(-1.0 + i / 100.0, g);
      ASSERT_TRUE(std::isfinite(value)) << "g " << g;
      ASSERT_GT(value, 0.0) << "g " << g;
    }
    if (std::abs(g) <= 0.99) {
      EXPECT_NEAR(sphereIntegral(g), 1.0, 1e-3) << "g " << g;
    }
  }
  EXPECT_NEAR(henyeyGreenstein(0.2, 0.0), 1.0 / (4.0 * M_PI), 1e-12);  // isotropic
  // |g| -> 1 is clamped to 0.999: the lobe's limit (a delta) has no finite peak.
  EXPECT_EQ(henyeyGreenstein(1.0, 1.0), henyeyGreenstein(1.0, shared::kMaxPhaseG));
  EXPECT_EQ(henyeyGreenstein(-1.0, -1.0), henyeyGreenstein(-1.0, -shared::kMaxPhaseG));
  EXPECT_GT(henyeyGreenstein(1.0, 0.3), henyeyGreenstein(-1.0, 0.3));  // g > 0 scatters forward
}

TEST(Scattering, ForwardFractionNeverExceedsOne) {
  Scattering s;
  for (double g : kGs) {
    s.phase.g1 = g;
    s.forwardSolidAngle = 4.0 * M_PI;
    EXPECT_LE(s.forwardFraction(), 1.0);
    EXPECT_GE(s.forwardFraction(), 0.0);
  }
  EXPECT_THROW({ s.albedo = 1.01; s.validate("test"); }, std::runtime_error);
}

// A smooth blob, densest at the centre.
std::vector<float> blob(const GridSize& size) {
  std::vector<float> density(size.voxels());
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        const glm::dvec3 p((x + 0.5) / size.x - 0.5, (y + 0.5) / size.y - 0.5, (z + 0.5) / size.z - 0.5);
        density[size.index(x, y, z)] = static_cast<float>(std::exp(-glm::dot(p, p) / 0.05));
      }
  return density;
}

std::vector<glm::dvec3> sunDirections() {
  return {{0, 1, 0},          {1, 0, 0},   {-1, 0, 0},  {0, 0, 1},  {0, 0, -1}, {0, -1, 0},
          glm::normalize(glm::dvec3(1, 1, 1)), glm::normalize(glm::dvec3(-0.3, 0.2, 0.9)),  // a diagonal, a grazing sun
          glm::normalize(glm::dvec3(0.2, -0.5, 0.8))};                                   // below the horizon
}

TEST(LightVolume, BoundedAndFiniteAtExtremeExtinctionAndAlbedo) {
  const GridSize size{12, 10, 14};
  const std::vector<float> density = blob(size);
  for (double extinction : {0.0, 1e-6, 1.0, 1e4})
    for (double albedo : {0.0, 1.0})
      for (const glm::dvec3& sun : sunDirections()) {
        Scattering s;
        s.extinction = extinction;
        s.albedo = albedo;
        const std::vector<double> light = lightVolumeCpu(density, size, size, {120, 100, 140}, sun, s);
        for (double v : light) {
          ASSERT_TRUE(std::isfinite(v));
          ASSERT_GE(v, 0.0);
          ASSERT_LE(v, 1.0);  // never more than the incident light
        }
        if (extinction == 0.0) {
          for (double v : light) ASSERT_EQ(v, 1.0);
        }
        if (extinction == 1e4 && albedo == 0.0) {
          EXPECT_LT(light[size.index(6, 5, 7)], 1e-6);  // the core is in full shadow
        }
      }
}

TEST(LightVolume, EachStepOnlyTakesLightAway) {
  // Along the sun's dominant axis, a voxel never has more light than the voxel
  // the sun reaches it through (for an axis-aligned sun the predecessor is a voxel).
  const GridSize size{8, 9, 10};
  const std::vector<float> density = blob(size);
  Scattering s;
  s.extinction = 0.5;
  const std::vector<double> light = lightVolumeCpu(density, size, size, {8, 9, 10}, {0, 1, 0}, s);
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y + 1 < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) ASSERT_LE(light[size.index(x, y, z)], light[size.index(x, y + 1, z)]);
}

// |swept - exact march| over every third cell: largest and mean.
std::pair<double, double> errorAgainstExactMarch(LightSweepMethod method, const glm::dvec3& sun) {
  const GridSize size{24, 20, 28};
  const std::vector<float> density = blob(size);
  const glm::dvec3 box(240, 200, 280);
  Scattering s;
  s.extinction = 0.05;
  const std::vector<double> swept = lightVolumeCpu(density, size, size, box, sun, s, fullSun, 0, method);
  double worst = 0.0, sum = 0.0;
  int count = 0;
  for (uint32_t z = 1; z < size.z; z += 3)
    for (uint32_t y = 1; y < size.y; y += 3)
      for (uint32_t x = 1; x < size.x; x += 3) {
        const glm::dvec3 uvw((x + 0.5) / size.x, (y + 0.5) / size.y, (z + 0.5) / size.z);
        const double error = std::abs(lightAtPointCpu(density, size, box, uvw, sun, s, 0.5) - swept[size.index(x, y, z)]);
        worst = std::max(worst, error);
        sum += error;
        ++count;
      }
  return {worst, sum / count};
}

TEST(LightVolume, BothSweepsApproximateTheExactMarchForAnySunDirectionTheRaysCloser) {
  for (const glm::dvec3& sun : sunDirections()) {
    const auto [raysWorst, raysMean] = errorAgainstExactMarch(LightSweepMethod::Rays, sun);
    const auto [sliceWorst, sliceMean] = errorAgainstExactMarch(LightSweepMethod::PerSlice, sun);
    // Interpolating once per slice blurs shadows by about a cell, once per cell far less; docs/clouds_rendering.md.
    EXPECT_LT(sliceWorst, 0.10) << "sun " << sun.x << "," << sun.y << "," << sun.z;
    EXPECT_LT(sliceMean, 0.02) << "sun " << sun.x << "," << sun.y << "," << sun.z;
    EXPECT_LT(raysWorst, 0.02) << "sun " << sun.x << "," << sun.y << "," << sun.z;
    EXPECT_LT(raysMean, 0.004) << "sun " << sun.x << "," << sun.y << "," << sun.z;
    EXPECT_LE(raysMean, sliceMean) << "sun " << sun.x << "," << sun.y << "," << sun.z;
    std::printf("sun (%+.2f %+.2f %+.2f): rays max error %.4f, mean %.4f; per slice %.4f, %.4f\n", sun.x, sun.y, sun.z, raysWorst,
                raysMean, sliceWorst, sliceMean);
  }
}

TEST(LightVolume, ALargeGridGetsTheLightCellsOfACoarserOneInTheSameBox) {
  const glm::dvec3 box{2400, 1600, 2400};  // the default cloud's: 37.5 m cells at 64^3, 3 optical depths a half-scale light cell
  EXPECT_EQ(lightScaleFor({64, 64, 64}, box, 0.04, 0.5, 3.0), 0.5) << "the default cloud keeps its light";
  EXPECT_EQ(lightScaleFor({128, 128, 128}, box, 0.04, 0.5, 3.0), 0.25) << "75 m cells: as deep as the default's";
  EXPECT_EQ(lightScaleFor({256, 256, 256}, box, 0.04, 0.5, 3.0), 0.25) << "1/4 at most";
  EXPECT_EQ(lightScaleFor({256, 256, 256}, box, 0.04, 1.0, 1.5), 0.25) << "high: 1.5 optical depths, 37.5 m cells";
  EXPECT_EQ(lightScaleFor({128, 128, 128}, box, 0.08, 0.5, 3.0), 0.5) << "a denser cloud keeps the finer light";
  EXPECT_EQ(lightScaleFor({128, 128, 128}, box, 0.04, 0.5, 0.0), 0.5) << "0: the light scale alone";
  EXPECT_EQ(lightScaleFor({64, 64, 64}, box, 0.01, 0.5, 3.0), 0.5) << "16 cells a side would be too few";
  EXPECT_EQ(lightScaleFor({256, 16, 256}, box, 0.01, 0.5, 3.0), 0.5) << "4 cells deep would be too few";
  EXPECT_EQ(lightScaleFor({128, 128, 128}, box, 0.0, 0.5, 3.0), 0.5) << "no extinction, no depth to judge by";
}

TEST(LightVolume, LightScaleAndTinyGrids) {
  EXPECT_EQ(lightGridSize({64, 64, 64}, 0.5), (GridSize{32, 32, 32}));
  EXPECT_EQ(lightGridSize({65, 3, 1}, 0.25), (GridSize{17, 1, 1}));
  for (const GridSize& size : {GridSize{1, 1, 1}, GridSize{256, 1, 256}}) {
    const std::vector<float> density(size.voxels(), 1.0f);
    for (const glm::dvec3& sun : sunDirections()) {
      Scattering s;
      s.extinction = 0.2;
      const std::vector<double> light = lightVolumeCpu(density, size, size, {100, 10, 100}, sun, s);
      for (double v : light) ASSERT_TRUE(std::isfinite(v) && v >= 0.0 && v <= 1.0);
    }
  }
}

}  // namespace
}  // namespace clouds
