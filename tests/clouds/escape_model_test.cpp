// The escape model of multiple scattering on the CPU (scattering.h): the
// visibility against its closed form, the octaves' exponents and weights at
// the extremes, and the one case the model must get exactly right: a cloud
// that only scatters, under a uniform sky and no sun, sends back the sky
// (it neither makes nor loses light), whatever its density.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "modules/clouds/light/light_orders.h"
#include "modules/clouds/light/light_visibility.h"
#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/render/raymarch_cpu.h"

namespace clouds {
namespace {

TEST(Visibility, OfAHomogeneousBoxIsTheMeanOfItsSixTransmittances) {
  const GridSize grid{8, 6, 4};
  const glm::dvec3 box(800.0, 300.0, 200.0);  // cells of 100 m, 50 m and 50 m
  const double extinction = 0.004;
  const std::vector<double> visibility = visibilityVolumeCpu(std::vector<float>(grid.voxels(), 1.0f), grid, grid, box, extinction);
  for (uint32_t z = 0; z < grid.z; ++z)
    for (uint32_t y = 0; y < grid.y; ++y)
      for (uint32_t x = 0; x < grid.x; ++x) {
        const glm::dvec3 centre = (glm::dvec3(x, y, z) + 0.5) / glm::dvec3(grid.x, grid.y, grid.z) * box;
        double expected = 0.0;
        for (int a = 0; a < 3; ++a) expected += std::exp(-extinction * centre[a]) + std::exp(-extinction * (box[a] - centre[a]));
        EXPECT_NEAR(visibility[grid.index(x, y, z)], expected / 6.0, 1e-12) << x << "," << y << "," << z;
      }
  for (double v : visibilityVolumeCpu(std::vector<float>(grid.voxels(), 0.0f), grid, grid, box, extinction)) EXPECT_EQ(v, 1.0);
}

TEST(EscapeModel, OctavesAreFiniteAndVanishWithTheAlbedo) {
  for (const MultipleScattering& m : {MultipleScattering::escapeModel(), MultipleScattering{}}) {
  ASSERT_TRUE(m.escapes());
  for (double albedo : {0.0, 0.5, 0.95, 0.99, 1.0})
    for (int octave = 0; octave < 8; ++octave) {
      const double exponent = m.octaveExponent(octave, albedo, 0.3), weight = m.octaveWeight(octave, albedo);
      EXPECT_TRUE(std::isfinite(exponent) && std::isfinite(weight)) << albedo << " " << octave;
      EXPECT_GE(exponent, 0.0);
      if (octave == 0) {
        EXPECT_EQ(exponent, 1.0) << "octave 0 is single scattering";
      } else if (albedo == 0.0) {
        EXPECT_EQ(weight, 0.0) << "a black cloud scatters nothing more than once";
      }
    }
  // Less absorption, slower decay: the octaves reach deeper at a higher albedo.
  EXPECT_LT(m.octaveExponent(1, 0.99, 0.3), m.octaveExponent(1, 0.9, 0.3));
  }
  Scattering s;
  s.forwardSolidAngle = 2.0;
  EXPECT_EQ(s.forwardFraction(), 0.0) << "the orders model's light volume is the plain transmittance";
  s.multiple = MultipleScattering::escapeModel();
  EXPECT_EQ(s.forwardFraction(), 0.0) << "the escape model's light volume is the plain transmittance";
  s.multiple = MultipleScattering::octavesModel();
  EXPECT_GT(s.forwardFraction(), 0.0);
}

// The sky light of both escape models: the escape model's term, and the orders model's V + X_sky, whose fixed point
// at albedo 1 is X_sky = 1 - V (light only scatters: every cell sends the sky on as it came).
TEST(EscapeModel, ACloudThatOnlyScattersReturnsTheUniformSky) {
  const GridSize grid{12, 10, 14};
  std::vector<float> density(grid.voxels());
  for (std::size_t i = 0; i < density.size(); ++i) density[i] = static_cast<float>(0.5 + 0.5 * std::sin(0.37 * double(i)));
  for (const MultipleScattering& model : {MultipleScattering::escapeModel(), MultipleScattering{}}) {
    CpuCloud cloud;
    cloud.grid = cloud.lightGrid = grid;
    cloud.density = density;
    cloud.boxMin = glm::dvec3(-600.0, 1000.0, -700.0);
    cloud.boxSize = glm::dvec3(1200.0, 1000.0, 1400.0);
    cloud.scattering.multiple = model;
    cloud.scattering.albedo = 1.0;
    cloud.scattering.extinction = 0.02;  // optical depths of 10 to 30 across
    cloud.light = lightVolumeCpu(density, grid, grid, cloud.boxSize, glm::dvec3(0.0, 1.0, 0.0), cloud.scattering);
    cloud.visibility = visibilityVolumeCpu(density, grid, grid, cloud.boxSize, cloud.scattering.extinction);
    cloud.orders = firstLightOrdersCpu(density, grid, grid, cloud.boxSize, cloud.scattering, cloud.light);
    if (model.model == ScatteringModel::Orders) {
      for (double v : cloud.visibility) cloud.skyOrders.push_back(1.0 - v);
      const std::vector<double> rho = lightCellDensities(density, grid, grid);
      const std::vector<double> next =
          skyOrdersCpu(rho, cloud.visibility, grid, cloud.boxSize, cloud.scattering.extinction, 1.0, 1, cloud.skyOrders);
      for (std::size_t i = 0; i < next.size(); ++i) ASSERT_NEAR(next[i], cloud.skyOrders[i], 1e-12) << "the fixed point, cell " << i;
      // From none, the iterations close in on it.
      double lastOff = 1e300;
      for (uint32_t iterations : {1u, 5u, 20u}) {
        const std::vector<double> x = skyOrdersCpu(rho, cloud.visibility, grid, cloud.boxSize, cloud.scattering.extinction, 1.0, iterations);
        double off = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) off += std::abs(x[i] - cloud.skyOrders[i]);
        EXPECT_LT(off, lastOff) << iterations << " iterations";
        lastOff = off;
      }
    }
    const CpuSky sky{glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(0.0), glm::dvec3(0.3, 0.4, 0.6)};  // no sun
    CloudQuality quality;
    quality.transmittanceCutoff = 0.0;
    int hits = 0;
    for (double dx : {-500.0, -100.0, 0.0, 300.0})
      for (double dy : {-400.0, 0.0, 350.0}) {
        const glm::dvec3 origin(dx, 1500.0 + dy, 3000.0), direction(0.0, 0.0, -1.0);
        const CpuMarch march = marchRayCpu(cloud, sky, origin, direction, 1e9, quality);
        hits += march.samples > 0;
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(march.radiance[c], sky.ambientRadiance[c] * (1.0 - march.transmittance), 1e-9) << dx << "," << dy;
      }
    EXPECT_GT(hits, 8);
  }
}

}  // namespace
}  // namespace clouds
