// With default settings the cloud lives for 10,000 steps: its cloud fraction
// stays inside the band documented in docs/clouds_simulation.md (it never
// dies out and never fills the grid).
#include <gtest/gtest.h>

#include "modules/clouds/sim/cloud_simulation.h"
#include "tests/support/gpu_test.h"
#include "engine/graph/run_now.h"

namespace clouds {
namespace {

class CaLongRun : public engine::testing::GpuTest {};

TEST_F(CaLongRun, DefaultCloudStaysInsideItsBandFor10000Steps) {
  constexpr double kLow = 0.02, kHigh = 0.10;  // of the grid's voxels; the default shape covers ~27%
  constexpr uint32_t kSteps = 10000, kEvery = 50;
  CloudKernels kernels(context());
  SimulationSettings settings;  // defaults: 64^3, fan2014, T_ext 2
  CloudSimulation simulation(context(), kernels, settings, "long run");
  double low = 1.0, high = 0.0;
  for (uint32_t done = 0; done < kSteps; done += kEvery) {
    engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addSteps(graph, kEvery); });
    const double fraction = simulation.readState().cloudFraction();
    low = std::min(low, fraction);
    high = std::max(high, fraction);
    ASSERT_GE(fraction, kLow) << "the cloud died out by step " << done + kEvery;
    ASSERT_LE(fraction, kHigh) << "the cloud filled the grid by step " << done + kEvery;
  }
  std::cout << "cloud fraction over " << kSteps << " steps: " << low << " to " << high << "\n";
}

}  // namespace
}  // namespace clouds
