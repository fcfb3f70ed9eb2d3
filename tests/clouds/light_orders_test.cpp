// The orders model's scattering orders (light_orders.h): the GPU's iterations against their CPU reference, the sun's
// and the sky's, from zero and warm-started from what an earlier update left, keeping the light image's other
// channels; the physics of
// the fixed point (no light without albedo, bounded, the over-relaxed iterations closing in on it); and a CloudLight's
// first light taking kFirstLightOrders iterations, an update one more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/gpu/barriers.h"
#include "engine/graph/run_now.h"
#include "modules/clouds/light/cloud_light.h"
#include "modules/clouds/light/light_gpu.h"
#include "modules/clouds/light/owned_light_target.h"
#include "modules/clouds/render/cloud_instance.h"
#include "modules/clouds/render/static_density.h"
#include "tests/support/cloud_harness.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

using engine::testing::GpuTest;

class LightOrdersTest : public GpuTest {
 protected:
  LightSweepKernel kernel_{context()};
};

// The largest difference relative to the largest value.
double relativeDifference(const std::vector<double>& cpu, const std::vector<float>& gpu, std::size_t stride, std::size_t channel) {
  double worst = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    worst = std::max(worst, std::abs(cpu[i] - gpu[stride * i + channel]));
    peak = std::max(peak, std::abs(cpu[i]));
  }
  return worst / peak;
}

TEST_F(LightOrdersTest, TheIterationsMatchTheirCpuReferenceFromZeroAndWarmStarted) {
  const GridSize grid{30, 22, 26};
  const glm::dvec3 box(900.0, 600.0, 800.0);
  const std::vector<float> values = testing::blobDensity(grid);
  const StaticDensity density(context(), grid, values, "test");
  const GridSize light = lightGridSize(grid, 0.5);
  LightSweepParams params{light, box, glm::normalize(glm::dvec3(0.4, 1.0, -0.3)), Scattering{}, 1.0f};
  params.scattering.extinction = 0.05;
  OwnedLightTarget target(context(), light, "test light");
  const VisibilityScratch scratch(context(), light, "test visibility scratch");
  const OrdersBuffer orders(context(), light, "test orders");
  const LightOrdersKernel::Params ordersParams{light, box, 0.05, 0.95, true};
  context().submitAndWait([&](VkCommandBuffer cmd) {
    kernel_.record(cmd, density.pairImage().view(), target.target(), params);
    engine::computeToComputeBarrier(context().vk(), cmd);
    kernel_.visibility().record(cmd, density.pairImage().view(), target.target().image, scratch, light, box, 0.05, 1.0f, 0);
  });
  const std::vector<float> lit = target.read(LightSweepMethod::Rays);
  std::vector<double> sunLight(light.voxels()), visibility(light.voxels());
  for (std::size_t i = 0; i < sunLight.size(); ++i) {
    sunLight[i] = lit[4 * i];
    visibility[i] = lit[4 * i + 2];
  }
  const std::vector<double> rho = lightCellDensities(values, grid, light);

  // Three iterations from zero, recorded as a first light's are (one pass at a time, as a spread update does).
  context().submitAndWait([&](VkCommandBuffer cmd) {
    for (uint32_t pass = 0; pass < 9; ++pass) {
      if (pass > 0) engine::computeToComputeBarrier(context().vk(), cmd);
      kernel_.orders().record(cmd, target.target().image, target.skyImage(), scratch, orders, ordersParams, pass, 1);
    }
  });
  const std::vector<float> three = target.read(LightSweepMethod::Rays);
  const std::vector<double> cpuThree = scatteringOrdersCpu(rho, sunLight, light, box, 0.05, 0.95, 3);
  EXPECT_LT(relativeDifference(cpuThree, three, 4, 0), 1e-4);
  const std::vector<double> skyThree = skyOrdersCpu(rho, visibility, light, box, 0.05, 0.95, 3);
  EXPECT_LT(relativeDifference(skyThree, target.readSky(), 1, 0), 1e-4) << "the sky's orders";
  // The sky's first scattering is brighter than the sun's (V against L / 4 pi), its orders too.
  EXPECT_GT(*std::max_element(skyThree.begin(), skyThree.end()), *std::max_element(cpuThree.begin(), cpuThree.end()));
  for (std::size_t i = 0; i < cpuThree.size(); ++i)
    for (int c : {1, 2, 3}) ASSERT_EQ(three[4 * i + c], lit[4 * i + c]) << "channel " << c << " of cell " << i << " is kept";

  // Two more, warm-started from what the buffer holds.
  LightOrdersKernel::Params warm = ordersParams;
  warm.fresh = false;
  context().submitAndWait(
      [&](VkCommandBuffer cmd) { kernel_.orders().record(cmd, target.target().image, target.skyImage(), scratch, orders, warm, 0, 6); });
  const std::vector<double> cpuFive = scatteringOrdersCpu(rho, sunLight, light, box, 0.05, 0.95, 2, cpuThree);
  EXPECT_LT(relativeDifference(cpuFive, target.read(LightSweepMethod::Rays), 4, 0), 1e-4);
  EXPECT_LT(relativeDifference(scatteringOrdersCpu(rho, sunLight, light, box, 0.05, 0.95, 5), target.read(LightSweepMethod::Rays), 4, 0),
            1e-4)
      << "two iterations on from three are five from zero";
  EXPECT_LT(relativeDifference(skyOrdersCpu(rho, visibility, light, box, 0.05, 0.95, 5), target.readSky(), 1, 0), 1e-4)
      << "the sky's, likewise";
}

// The share of the fixed point's light (where the density is) that `x` is off it.
double offFixedPoint(const std::vector<double>& x, const std::vector<double>& fixed, const std::vector<double>& rho) {
  double off = 0.0, total = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (rho[i] > 0.05) {
      off += std::abs(x[i] - fixed[i]);
      total += fixed[i];
    }
  return off / total;
}

TEST(LightOrdersCpu, NoAlbedoNoOrdersAndTheOverRelaxedIterationsConvergeFasterToTheFixedPoint) {
  const GridSize grid{16, 12, 14};
  const std::vector<float> values = testing::blobDensity(grid);
  const glm::dvec3 box(800.0, 600.0, 700.0);
  const std::vector<double> rho = lightCellDensities(values, grid, grid);
  const std::vector<double> light(grid.voxels(), 1.0);
  for (double x : scatteringOrdersCpu(rho, light, grid, box, 0.05, 0.0, 8)) EXPECT_EQ(x, 0.0) << "a black cloud scatters once only";
  const std::vector<double> fixed = scatteringOrdersCpu(rho, light, grid, box, 0.05, 0.95, 400);
  // The fixed point itself: an iteration more leaves it (to rounding).
  EXPECT_LT(offFixedPoint(scatteringOrdersCpu(rho, light, grid, box, 0.05, 0.95, 1, fixed), fixed, rho), 1e-9);
  double last = 1.0;
  for (uint32_t n : {2u, 5u, 10u, kFirstLightOrders}) {
    const std::vector<double> x = scatteringOrdersCpu(rho, light, grid, box, 0.05, 0.95, n);
    for (double v : x) ASSERT_TRUE(std::isfinite(v) && v >= 0.0) << n << " iterations";
    const double off = offFixedPoint(x, fixed, rho);
    EXPECT_LT(off, last) << n << " iterations come closer";
    last = off;
  }
  EXPECT_LT(last, 0.05) << "a first light's iterations are within 5% of the fixed point";
  // Light that arrives from all around: below the light scattered once that a cell would see if the whole
  // sphere around it were lit (albedo / (1 - albedo) times it, an infinite medium's sum) ...
  const double bound = 0.95 / (4.0 * M_PI) * 0.95 / (1.0 - 0.95);
  for (double x : fixed) EXPECT_LT(x, bound);
  // ... and above zero where the density is.
  EXPECT_GT(*std::max_element(fixed.begin(), fixed.end()), 0.1 * 0.95 / (4.0 * M_PI));
}

// A first light takes kFirstLightOrders iterations where they cost little, as many as fit in kFirstLightOrdersMs
// where they do not (the rest come with the next updates), and never fewer than an update takes.
TEST(LightOrdersCpu, AFirstLightTakesWhatFitsInItsBudget) {
  EXPECT_EQ(firstLightOrders({32, 32, 32}, 1), kFirstLightOrders) << "1.2 ms an iteration";
  EXPECT_EQ(firstLightOrders({64, 64, 64}, 1), 8u) << "6.0 ms an iteration";
  EXPECT_EQ(firstLightOrders({128, 128, 128}, 1), 1u) << "61 ms an iteration";
  EXPECT_EQ(firstLightOrders({128, 128, 128}, 4), 4u) << "an update's own";
  EXPECT_LE(firstLightOrders({64, 64, 64}, 1) * ordersIterationMs({64, 64, 64}), kFirstLightOrdersMs);
}

TEST_F(LightOrdersTest, AFirstLightTakesItsOrdersAndAnUpdateOneMore) {
  const GridSize grid{24, 20, 22};
  const std::vector<float> values = testing::blobDensity(grid);
  StaticDensity density(context(), grid, values, "test");
  CloudPipelines pipelines(context());
  CloudLight light(context(), pipelines.light, grid, {0.5, 0.0}, "orders");
  CloudLight::Inputs inputs;
  inputs.boxSize = glm::dvec3(900.0, 700.0, 800.0);
  inputs.sunDirection = glm::normalize(glm::dvec3(0.2, 1.0, 0.1));
  inputs.scattering.extinction = 0.05;
  auto frame = [&] {
    engine::RenderGraph graph;
    inputs.densityPairs = density.addPasses(graph).pairs;
    light.addPasses(graph, inputs);
    engine::executeGraphNow(context(), graph);
  };
  frame();
  const std::vector<float> lit = light.read(CloudLight::LightChannel::Light);
  const std::vector<double> sunLight(lit.begin(), lit.end());
  const std::vector<double> rho = lightCellDensities(values, grid, light.size());
  const std::vector<double> first =
      scatteringOrdersCpu(rho, sunLight, light.size(), inputs.boxSize, 0.05, 0.95, kFirstLightOrders);
  EXPECT_LT(relativeDifference(first, light.read(CloudLight::LightChannel::Orders), 1, 0), 1e-4);
  const std::vector<float> seen = light.read(CloudLight::LightChannel::Visibility);
  const std::vector<double> visibility(seen.begin(), seen.end());
  const std::vector<double> skyFirst = skyOrdersCpu(rho, visibility, light.size(), inputs.boxSize, 0.05, 0.95, kFirstLightOrders);
  EXPECT_LT(relativeDifference(skyFirst, light.read(CloudLight::LightChannel::SkyOrders), 1, 0), 1e-4) << "the sky's";
  inputs.sunDirection = glm::normalize(glm::dvec3(0.2, 1.0, 0.12));  // a little further: an update, not an edit
  frame();
  const std::vector<float> moved = light.read(CloudLight::LightChannel::Light);
  const std::vector<double> cpu =
      scatteringOrdersCpu(rho, std::vector<double>(moved.begin(), moved.end()), light.size(), inputs.boxSize, 0.05, 0.95, 1, first);
  EXPECT_LT(relativeDifference(cpu, light.read(CloudLight::LightChannel::Orders), 1, 0), 1e-4) << "one iteration on";
  for (std::size_t i = 0; i < lit.size(); ++i)
    ASSERT_NEAR(lit[i], sunLight[i], 1e-6 * std::max(1.0, sunLight[i])) << "the light itself, not the orders, cell " << i;
  Scattering escape;
  escape.multiple = MultipleScattering::escapeModel();
  inputs.scattering = escape;
  frame();
  EXPECT_THROW(light.read(CloudLight::LightChannel::Orders), std::logic_error) << "the escape model has no orders";
  EXPECT_THROW(light.read(CloudLight::LightChannel::SkyOrders), std::logic_error);
}

}  // namespace
}  // namespace clouds
