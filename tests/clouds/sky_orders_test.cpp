// The orders model's sky light (light_orders.h): the march lights a cloud by the sky with its visibility plus the
// sky's scattering orders X_sky, swept beside the sun's. Under the sky alone (the sun below the horizon) the GPU's
// march matches the CPU reference pixel by pixel, and it differs from what the sky would give without its orders
// (V alone, or the escape model's term) by far more than that tolerance, so a march that dropped them fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/cloud_harness.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

using testing::CloudHarness;
using testing::HarnessResult;
using testing::HarnessScene;

class SkyOrdersTest : public engine::testing::GpuTestWith<CloudHarness> {};

TEST_F(SkyOrdersTest, TheSkyLightsTheCloudWithItsOrdersAsTheCpuDoes) {
  HarnessScene scene;
  scene.grid = {20, 16, 18};
  scene.camera.position = {0.0f, 950.0f, 600.0f};
  scene.camera.pitchDegrees = 0.0f;
  scene.scattering.extinction = 0.06;  // about 10 optical depths across: the sky's light scatters many times
  scene.scattering.albedo = 0.99;
  scene.quality.jitter = false;
  scene.quality.lightScale = 1.0;
  scene.environment.sunElevationDegrees = -20.0f;  // below the horizon: the sky alone
  const HarnessResult r = shared().render(scene);
  ASSERT_EQ(r.cpuSky.sunRadiance, glm::dvec3(0.0)) << "the sun must not light this cloud";

  HarnessResult withoutOrders = r;  // V alone
  std::fill(withoutOrders.cpuCloud.skyOrders.begin(), withoutOrders.cpuCloud.skyOrders.end(), 0.0);
  HarnessResult escapeSky = r;  // the escape model's V + (1 - V) V^(beta kappa)
  escapeSky.cpuCloud.scattering.multiple = MultipleScattering::escapeModel();
  double off = 0.0, offWithout = 0.0, offEscape = 0.0, total = 0.0;
  int hits = 0;
  for (uint32_t y = 0; y < scene.extent.height; ++y)
    for (uint32_t x = 0; x < scene.extent.width; ++x) {
      const CpuMarch cpu = r.cpuPixel(x, y, scene.extent, scene.quality);
      if (cpu.transmittance > 0.9) continue;  // the cloud's pixels
      const glm::vec4 gpu = r.pixels[y * scene.extent.width + x];
      ++hits;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(gpu[c], cpu.radiance[c], 0.005 + 0.01 * cpu.radiance[c]) << x << "," << y << " channel " << c;
      const CpuMarch without = withoutOrders.cpuPixel(x, y, scene.extent, scene.quality);
      EXPECT_GT(gpu.b, without.radiance.b) << x << "," << y << ": the orders only add light";
      off += std::abs(gpu.b - cpu.radiance.b);
      offWithout += std::abs(gpu.b - without.radiance.b);
      offEscape += std::abs(gpu.b - escapeSky.cpuPixel(x, y, scene.extent, scene.quality).radiance.b);
      total += cpu.radiance.b;
    }
  ASSERT_GT(hits, 40) << "the cloud should cover part of the image";
  std::printf("sky orders: over %d pixels, mean |GPU - CPU| %.2e, against V alone %.2e, against the escape sky %.2e, mean %.3f\n",
              hits, off / hits, offWithout / hits, offEscape / hits, total / hits);
  EXPECT_GT(offWithout, 10.0 * off) << "the orders are a large share of the sky's light in a white cloud";
  EXPECT_GT(offEscape, 3.0 * off) << "and they light it otherwise than the escape model's term";
}

}  // namespace
}  // namespace clouds
