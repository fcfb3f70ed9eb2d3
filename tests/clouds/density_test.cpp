// The continuous density: GPU vs CPU, r = 0 is the binary field, and the
// temporal blend's endpoints are the two states.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>

#include <glm/gtc/packing.hpp>  // unpackHalf1x16

#include "modules/clouds/sim/ca_cpu.h"
#include "modules/clouds/sim/cloud_simulation.h"
#include "modules/clouds/sim/density.h"
#include "tests/support/gpu_test.h"
#include "engine/graph/run_now.h"
#include "shared/clouds_interface.h"

namespace clouds {
namespace {

float maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// The previous and current halves of density pairs, as two densities.
std::pair<std::vector<float>, std::vector<float>> halves(const std::vector<glm::vec2>& pairs) {
  std::pair<std::vector<float>, std::vector<float>> out;
  for (const glm::vec2& p : pairs) {
    out.first.push_back(p.x);
    out.second.push_back(p.y);
  }
  return out;
}

TEST(DensityKernel, RadiusZeroIsTheBinaryFieldAndWeightsFallOff) {
  const DensityKernel zero = DensityKernel::make(0);
  ASSERT_EQ(zero.taps.size(), 1u);
  EXPECT_FLOAT_EQ(zero.taps[0].weight * zero.inverseWeightSum, 1.0f);
  const DensityKernel one = DensityKernel::make(1), two = DensityKernel::make(2);
  EXPECT_EQ(one.taps.size(), 7u);   // centre and the six faces
  EXPECT_EQ(two.taps.size(), 33u);  // |d| <= 2
  for (const KernelTap& t : two.taps) {
    EXPECT_GT(t.weight, 0.0f);
    EXPECT_LE(t.weight, 1.0f);
  }
  EXPECT_THROW(DensityKernel::make(DensityKernel::kMaxRadius + 1), std::runtime_error);
}

TEST(DensityHalf, BitsAreThoseOfARoundToNearestEvenConversion) {
  // Every half value from 0 to 1 (subnormals included), the points just
  // either side of the midpoint to the next one, and the midpoint itself,
  // which goes to the even neighbour.
  for (uint32_t h = 0; h < 0x3c00u; ++h) {
    const float low = glm::unpackHalf1x16(static_cast<uint16_t>(h)), high = glm::unpackHalf1x16(static_cast<uint16_t>(h + 1));
    const float mid = (low + high) / 2;  // exact in float
    ASSERT_EQ(shared::densityHalfBits(low), h);
    ASSERT_EQ(shared::densityHalfBits(std::nextafter(mid, 0.0f)), h) << low;
    ASSERT_EQ(shared::densityHalfBits(std::nextafter(mid, 1.0f)), h + 1) << low;
    ASSERT_EQ(shared::densityHalfBits(mid), h % 2 == 0 ? h : h + 1) << low;
  }
  EXPECT_EQ(shared::densityHalfBits(1.0f), 0x3c00u);
}

TEST(DensityCpu, FullCloudIsOneInsideAndFadesAtTheGridEdge) {
  CaState state(GridSize{9, 9, 9});
  std::fill(state.cld.begin(), state.cld.end(), 1);
  const std::vector<float> d = smoothDensity(state, DensityKernel::make(2));
  EXPECT_NEAR(d[state.size.index(4, 4, 4)], 1.0f, 1e-6f);
  EXPECT_LT(d[state.size.index(0, 0, 0)], 0.9f);  // the air beyond the grid holds no cloud
  for (float v : d) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f + 1e-6f);
  }
}

class DensityGpuTest : public engine::testing::GpuTestWith<CloudKernels> {
 protected:
  // A developed cloud state on a grid whose x is not a multiple of 32.
  static CaState developedState(const CaConfig& config, uint32_t steps) {
    return steppedOnCpu(config, initialState(config, ProbabilityField::build(config)), steps);
  }
  // `state` stepped `steps` times by the CPU automaton, the step indices from 0 (as a simulation started from it
  // numbers them).
  static CaState steppedOnCpu(const CaConfig& config, CaState state, uint32_t steps) {
    const ProbabilityField field = ProbabilityField::build(config);
    const CpuAutomaton automaton(config, field);
    CaState next(config.size);
    for (uint32_t t = 0; t < steps; ++t) {
      automaton.step(state, next, t);
      std::swap(state, next);
    }
    return state;
  }
  // A 40x24x32 grid (x no multiple of 32) stepping 10 times a second.
  // Frame `f` of 60 Hz frames recorded and run: its passes.
  uint32_t framePasses(CloudSimulation& simulation, int f) {
    engine::RenderGraph graph;
    simulation.addFramePasses(graph, f / 60.0);
    const uint32_t passes = graph.passCount();
    engine::executeGraphNow(context(), graph);
    return passes;
  }
  static SimulationSettings tenStepsASecond() {
    SimulationSettings settings;
    settings.ca.size = {40, 24, 32};
    settings.stepsPerSecond = 10.0;
    return settings;
  }
};

TEST_F(DensityGpuTest, MatchesTheCpuForEveryRadius) {
  // x not a multiple of 32; then a row of ten words in three groups of four,
  // so the taps' neighbour words cross groups.
  for (const GridSize size : {GridSize{45, 30, 27}, GridSize{300, 10, 8}}) {
    CaConfig config;
    config.size = size;
    const CaState state = developedState(config, 40);
    ASSERT_GT(state.cloudFraction(), 0.01) << size.text();
    for (uint32_t radius = 0; radius <= DensityKernel::kMaxRadius; ++radius) {
      const std::string where = size.text() + ", radius " + std::to_string(radius);
      SimulationSettings settings;
      settings.ca = config;
      settings.densityRadius = radius;
      settings.densityPrecision = DensityPrecision::Float;
      CloudSimulation simulation(context(), shared(), settings, "density test", &state);
      engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addDensityPasses(graph); });
      const std::vector<float> cpu = smoothDensity(state, DensityKernel::make(radius));
      EXPECT_LE(maxDifference(simulation.readDensity(), cpu), 1e-6f) << where;
      if (radius == 0) {
        std::vector<float> binary(state.cld.begin(), state.cld.end());
        EXPECT_EQ(simulation.readDensity(), binary) << where;
      }
      // Half precision: within half's rounding (2^-11 relative).
      settings.densityPrecision = DensityPrecision::Half;
      CloudSimulation half(context(), shared(), settings, "density test half", &state);
      engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { half.addDensityPasses(graph); });
      EXPECT_LE(maxDifference(half.readDensity(), cpu), 1.0f / 2048.0f) << where;
    }
  }
}

TEST_F(DensityGpuTest, TemporalBlendEndpointsAreTheTwoStates) {
  SimulationSettings settings = tenStepsASecond();
  settings.densityPrecision = DensityPrecision::Float;
  const CaConfig& config = settings.ca;
  const CaState start = developedState(config, 30);
  CloudSimulation simulation(context(), shared(), settings, "blend test", &start);
  const DensityKernel kernel = DensityKernel::make(1);
  const std::vector<float> before = smoothDensity(start, kernel);

  // Frame at t = 0: both history slots hold the start state.
  engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addFramePasses(graph, 0.0); });
  EXPECT_LE(maxDifference(simulation.readDensity(), before), 1e-6f);
  // t = 0.1 s: one step is due, and no time has passed since it: density = previous state.
  engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addFramePasses(graph, 0.1); });
  EXPECT_EQ(simulation.steps(), 1u);
  const std::vector<float> after = smoothDensity(simulation.readState(), kernel);
  ASSERT_GT(maxDifference(before, after), 0.01f) << "one step should change the cloud";
  EXPECT_FLOAT_EQ(simulation.blendFactor(), 0.0f);
  const std::vector<glm::vec2> pairs = simulation.readPairs();
  const auto [previous, current] = halves(pairs);
  EXPECT_LE(maxDifference(previous, before), 1e-6f);
  EXPECT_LE(maxDifference(current, after), 1e-6f);
  // The blend's endpoints are the two states exactly.
  EXPECT_EQ(simulation.readDensity(0.0f), previous);
  EXPECT_EQ(simulation.readDensity(1.0f), current);
  // Halfway to the next step: the average.
  engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addFramePasses(graph, 0.15); });
  EXPECT_EQ(simulation.steps(), 1u);
  EXPECT_NEAR(simulation.blendFactor(), 0.5f, 1e-5f);
  EXPECT_LE(maxDifference(simulation.readDensity(), blendDensity(before, after, simulation.blendFactor())), 1e-6f);
}

TEST_F(DensityGpuTest, TheSampledImageHoldsEveryPairAfterUploadsOfTheContentBoxOnly) {
  SimulationSettings settings;
  settings.ca.size = {48, 32, 40};
  settings.ca.shape = {{{0.5f, 0.45f, 0.5f}, {0.22f, 0.2f, 0.22f}}};
  settings.stepsPerSecond = 10.0;
  CloudSimulation simulation(context(), shared(), settings, "box upload");
  const DensityKernel kernel = DensityKernel::make(settings.densityRadius);
  std::vector<float> previous = smoothDensity(simulation.readState(), kernel);
  for (int frame = 0; frame <= 12; ++frame) {
    engine::RenderGraph graph;
    const DensityFrame density = simulation.addFramePasses(graph, frame * 0.1);
    const GridSize& g = settings.ca.size;
    ASSERT_LT(uint64_t{density.content.max.x - density.content.min.x} * (density.content.max.y - density.content.min.y) *
                  (density.content.max.z - density.content.min.z),
              g.voxels() / 2)
        << "the box must leave most of the grid out, or this tests nothing";
    engine::executeGraphNow(context(), graph);
    const std::vector<glm::vec2> image = simulation.readPairImage(), pairs = simulation.readPairs();
    ASSERT_EQ(simulation.steps(), uint64_t(frame));
    ASSERT_EQ(image, pairs) << "frame " << frame;
    // One step a frame: the pairs hold the last two states' densities, also
    // where the smoothing skipped words the pair support had cleared.
    const std::vector<float> current = smoothDensity(simulation.readState(), kernel);
    const auto [gpuPrevious, gpuCurrent] = halves(pairs);
    EXPECT_LE(maxDifference(gpuCurrent, current), 1.0f / 2048.0f) << "frame " << frame;
    EXPECT_LE(maxDifference(gpuPrevious, frame == 0 ? current : previous), 1.0f / 2048.0f) << "frame " << frame;
    previous = current;
  }
  EXPECT_GE(simulation.steps(), 10u);
  EXPECT_GT(simulation.readState().cloudFraction(), 0.0) << "a cloud must have formed";
}

TEST_F(DensityGpuTest, AStaticCloudAddsNoPassAfterItsFirstFrame) {
  SimulationSettings settings;
  settings.ca.size = {32, 16, 16};
  settings.dynamics = false;
  CloudSimulation simulation(context(), shared(), settings, "static");
  for (int frame = 0; frame < 3; ++frame) {
    engine::RenderGraph graph;
    const DensityFrame density = simulation.addFramePasses(graph, frame * 0.5);
    EXPECT_EQ(graph.passCount(), frame == 0 ? 3u : 0u) << "frame " << frame;  // smooth, support, upload; then nothing
    EXPECT_TRUE(density.pairs.valid());
    engine::executeGraphNow(context(), graph);
  }
  EXPECT_EQ(simulation.steps(), 0u);
}

TEST_F(DensityGpuTest, StepsFollowTheirOwnRateNotTheFrameRate) {
  SimulationSettings settings;
  settings.ca.size = {32, 16, 16};
  settings.stepsPerSecond = 10.0;
  settings.maxStepsPerFrame = 4;
  CloudSimulation simulation(context(), shared(), settings, "clock");
  std::vector<uint64_t> stepsAfterFrame;
  for (int frame = 0; frame <= 60; ++frame) {  // 60 fps for one second
    engine::RenderGraph graph;
    simulation.addFramePasses(graph, frame / 60.0);
    engine::executeGraphNow(context(), graph);
    stepsAfterFrame.push_back(simulation.steps());
  }
  EXPECT_EQ(stepsAfterFrame.back(), 10u);
  EXPECT_EQ(stepsAfterFrame[30], 5u);
  // A long stall runs at most maxStepsPerFrame steps in one frame.
  engine::RenderGraph graph;
  simulation.addFramePasses(graph, 100.0);
  engine::executeGraphNow(context(), graph);
  EXPECT_EQ(simulation.steps(), 14u);
}

TEST_F(DensityGpuTest, AWarmUpBeforeTheFirstFrameIsWhereTheClockStarts) {
  SimulationSettings settings;
  settings.ca.size = {40, 20, 24};
  settings.stepsPerSecond = 10.0;
  CloudSimulation simulation(context(), shared(), settings, "warm");
  simulation.runSteps(25);
  EXPECT_EQ(simulation.steps(), 25u);
  const CaState expected = developedState(settings.ca, 25);
  ASSERT_GT(expected.cloudFraction(), 0.0);
  const CaState warm = simulation.readState();
  EXPECT_EQ(warm.cld, expected.cld);
  EXPECT_EQ(warm.hum, expected.hum);
  EXPECT_EQ(warm.ext, expected.ext);
  // The first frame shows the warmed state without stepping; 0.1 s later, one step.
  engine::RenderGraph first;
  simulation.addFramePasses(first, 0.0);
  EXPECT_EQ(first.passCount(), 3u);  // smooth, support, upload
  engine::executeGraphNow(context(), first);
  engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addFramePasses(graph, 0.1); });
  EXPECT_EQ(simulation.steps(), 26u);
}

TEST_F(DensityGpuTest, AtSixtyHertzAStepsPassesRunOverThreeFramesAndTheStatesStayExact) {
  const SimulationSettings settings = tenStepsASecond();
  const CaConfig& config = settings.ca;
  const CaState start = developedState(config, 30);
  CloudSimulation simulation(context(), shared(), settings, "ahead test", &start);
  auto frame = [&](int f) {
    engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addFramePasses(graph, f / 60.0); });
  };
  const CaState one = steppedOnCpu(config, start, 1);
  const std::vector<float> smoothedOne = smoothDensity(one, DensityKernel::make(settings.densityRadius));
  for (int f = 0; f <= 4; ++f) frame(f);
  // Step 1 falls due at 0.1 s (frame 6). Frame 4 ran its CA pass ahead; the cloud shows no step yet.
  EXPECT_EQ(simulation.steps(), 0u);
  EXPECT_EQ(simulation.readState(), one) << "the next state, run ahead";
  const std::vector<float> shown = simulation.readDensity(1.0f);
  frame(5);  // the smoothing, ahead: in the pairs buffer, not in what the frames sample
  EXPECT_EQ(simulation.steps(), 0u);
  EXPECT_LE(maxDifference(halves(simulation.readPairs()).second, smoothedOne), 1.0f / 2048.0f);
  EXPECT_EQ(simulation.readDensity(1.0f), shown);
  frame(6);  // due: uploaded and shown, not stepped or smoothed again
  EXPECT_EQ(simulation.steps(), 1u);
  EXPECT_EQ(simulation.readState(), one);
  EXPECT_LE(maxDifference(simulation.readDensity(1.0f), smoothedOne), 1.0f / 2048.0f);
  EXPECT_EQ(simulation.readDensity(0.0f), shown) << "the state before it, now the previous half";
  for (int f = 7; f <= 60; ++f) frame(f);
  EXPECT_EQ(simulation.steps(), 10u);
  EXPECT_EQ(simulation.readState(), steppedOnCpu(config, start, 10)) << "a second of 60 Hz frames: ten exact steps";
}

// A large grid's smoothing runs ahead in parts, a frame each (SimulationSettings::smoothPartCells; here forced on a
// small grid): no frame carries it whole, and the density is the same.
TEST_F(DensityGpuTest, ALargeGridsSmoothingRunsAheadInPartsAFrameEach) {
  SimulationSettings settings = tenStepsASecond();
  settings.smoothPartCells = 1;  // as many parts as allowed: four
  const CaState start = developedState(settings.ca, 30);
  CloudSimulation simulation(context(), shared(), settings, "smoothing in parts", &start);
  auto passesAt = [&](int f) { return framePasses(simulation, f); };
  for (int f = 0; f <= 6; ++f) passesAt(f);  // step 1, due on frame 6 (the first frame knows no frame interval yet)
  ASSERT_EQ(simulation.steps(), 1u);
  EXPECT_EQ(passesAt(7), 1u) << "step 2 falls due on frame 12: its CA pass five frames ahead";
  for (int f = 8; f <= 11; ++f) EXPECT_EQ(passesAt(f), 1u) << "frame " << f << ": a part of the smoothing";
  const std::vector<float> smoothedTwo = smoothDensity(steppedOnCpu(settings.ca, start, 2), DensityKernel::make(settings.densityRadius));
  EXPECT_LE(maxDifference(halves(simulation.readPairs()).second, smoothedTwo), 1.0f / 2048.0f) << "the four parts make the whole";
  EXPECT_EQ(passesAt(12), 2u) << "due: the support pass and the upload, no smoothing left";
  EXPECT_EQ(simulation.steps(), 2u);
  EXPECT_LE(maxDifference(simulation.readDensity(1.0f), smoothedTwo), 1.0f / 2048.0f);
  for (int f = 13; f <= 60; ++f) passesAt(f);
  EXPECT_EQ(simulation.steps(), 10u);
  EXPECT_EQ(simulation.readState(), steppedOnCpu(settings.ca, start, 10)) << "ten exact steps";
  EXPECT_LE(maxDifference(simulation.readDensity(1.0f), smoothDensity(steppedOnCpu(settings.ca, start, 10),
                                                                      DensityKernel::make(settings.densityRadius))),
            1.0f / 2048.0f);
}

// A host that calls recordShadows() and then record() asks for each frame's density twice at the same time: the
// second call adds no work ahead, so the CA pass and the smoothing still run ahead on frames of their own.
TEST_F(DensityGpuTest, ASecondCallForTheSameFrameRunsNoStepWorkAhead) {
  const SimulationSettings settings = tenStepsASecond();
  const CaState start = developedState(settings.ca, 30);
  CloudSimulation simulation(context(), shared(), settings, "twice a frame", &start);
  auto passesAt = [&](int f) { return framePasses(simulation, f); };
  for (int f = 0; f <= 3; ++f) {
    passesAt(f);
    EXPECT_EQ(passesAt(f), 0u) << "frame " << f << ", its second call";
  }
  EXPECT_EQ(passesAt(4), 1u) << "the CA pass, ahead";
  EXPECT_EQ(passesAt(4), 0u) << "no smoothing on the same frame";
  EXPECT_EQ(passesAt(5), 1u) << "the smoothing, ahead, the frame after";
  EXPECT_EQ(passesAt(5), 0u);
  EXPECT_GE(passesAt(6), 1u) << "due: support and upload";
  EXPECT_EQ(simulation.steps(), 1u);
}

}  // namespace
}  // namespace clouds
