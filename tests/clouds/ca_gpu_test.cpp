// The GPU automaton equals the CPU oracle bit for bit after 200 steps, over
// grid sizes, rules, probabilities on/off and wind on/off.
#include <gtest/gtest.h>

#include <memory>

#include "modules/clouds/sim/ca_cpu.h"
#include "modules/clouds/sim/cloud_simulation.h"
#include "tests/support/gpu_test.h"
#include "engine/graph/run_now.h"

namespace clouds {
namespace {

struct Case {
  GridSize size;
  NeighbourRule rule;
  bool probabilities;
  bool wind;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::to_string(c.size.x) + "x" + std::to_string(c.size.y) + "x" + std::to_string(c.size.z) + "_" +
         ruleName(c.rule) + (c.probabilities ? "_probabilities" : "_rules_only") + (c.wind ? "_wind" : "_still");
}

CaConfig configFor(const Case& c) {
  CaConfig config;
  config.size = c.size;
  config.rule = c.rule;
  config.seed = 12345u + c.size.x;
  // Exercise the timer planes: none, a few, and all eight.
  config.extinctionDelay = c.size.x == 31 ? 255u : (c.size.x % 2 == 0 ? 0u : 5u);
  if (c.probabilities)
    config.probabilities = {0.2, 0.02, 0.1, 2.0};  // busier than the defaults, to hit every branch
  else
    config.probabilities = {0.0, 0.0, 0.0, 0.0};
  config.shape = {{{0.5f, 0.5f, 0.5f}, {0.6f, 0.6f, 0.6f}}, {{0.1f, 0.2f, 0.9f}, {0.3f, 0.3f, 0.3f}}};
  config.wind = {c.wind, 0.3, 0.9, {}};
  return config;
}

std::string firstDifference(const CaState& gpu, const CaState& cpu) {
  const char* names[5] = {"hum", "act", "cld", "ext", "timer"};
  const std::vector<uint8_t>* a[5] = {&gpu.hum, &gpu.act, &gpu.cld, &gpu.ext, &gpu.timer};
  const std::vector<uint8_t>* b[5] = {&cpu.hum, &cpu.act, &cpu.cld, &cpu.ext, &cpu.timer};
  std::size_t count = 0;
  std::string first;
  for (int k = 0; k < 5; ++k)
    for (std::size_t v = 0; v < a[k]->size(); ++v)
      if ((*a[k])[v] != (*b[k])[v]) {
        if (count++ == 0) {
          const GridSize& g = gpu.size;
          first = std::string(names[k]) + " at (" + std::to_string(v % g.x) + ", " + std::to_string(v / g.x % g.y) + ", " +
                  std::to_string(v / g.x / g.y) + "): gpu " + std::to_string((*a[k])[v]) + ", cpu " + std::to_string((*b[k])[v]);
        }
      }
  return count == 0 ? "" : std::to_string(count) + " differences, first " + first;
}

class CaGpuMatchesCpu : public engine::testing::GpuTestWith<CloudKernels>, public ::testing::WithParamInterface<Case> {};

TEST_P(CaGpuMatchesCpu, After200Steps) {
  constexpr uint32_t kSteps = 200;
  const CaConfig config = configFor(GetParam());
  const ProbabilityField field = ProbabilityField::build(config);
  CaState cpu = initialState(config, field), next(config.size);
  const CpuAutomaton automaton(config, field);
  double peak = 0.0;
  for (uint32_t t = 0; t < kSteps; ++t) {
    automaton.step(cpu, next, t);
    std::swap(cpu, next);
    peak = std::max(peak, cpu.cloudFraction());
  }

  SimulationSettings settings;
  settings.ca = config;
  CloudSimulation simulation(context(), shared(), settings, "test cloud");
  // Two graphs, so the ping-pong state also crosses a submission.
  engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addSteps(graph, kSteps / 2); });
  engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addSteps(graph, kSteps / 2); });
  const CaState gpu = simulation.readState();
  EXPECT_EQ(simulation.steps(), kSteps);
  EXPECT_EQ(firstDifference(gpu, cpu), "");
  if (config.size.voxels() > 1) {
    EXPECT_GT(peak, 0.0) << "the case never formed a cloud: it tests little";
  }
}

std::vector<Case> allCases() {
  std::vector<Case> cases;
  for (GridSize size : {GridSize{1, 1, 1}, GridSize{31, 17, 5}, GridSize{64, 64, 64}, GridSize{100, 40, 70}})
    for (NeighbourRule rule : {NeighbourRule::Dobashi, NeighbourRule::DobashiWind, NeighbourRule::Fan2014})
      for (bool probabilities : {false, true})
        for (bool wind : {false, true}) cases.push_back({size, rule, probabilities, wind});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Sweep, CaGpuMatchesCpu, ::testing::ValuesIn(allCases()), caseName);

}  // namespace
}  // namespace clouds
