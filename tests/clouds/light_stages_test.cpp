// A light update spread over frames (LightSettings::updateFrames): the march keeps the last complete light
// until the update's last frame, which then holds exactly what an update in one frame computes, for each model;
// a cloud's first light is whole at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "engine/graph/run_now.h"
#include "modules/clouds/light/cloud_light.h"
#include "modules/clouds/render/cloud_instance.h"
#include "modules/clouds/render/static_density.h"
#include "modules/clouds/sim/cloud_simulation.h"
#include "tests/support/cloud_harness.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

using engine::testing::GpuTest;
using Channel = CloudLight::LightChannel;

class LightStagesTest : public GpuTest {
 protected:
  // One frame: each light's passes for `sun`, executed.
  void frame(std::vector<CloudLight*> lights, StaticDensity& density, const glm::dvec3& sun, const Scattering& scattering) {
    engine::RenderGraph graph;
    CloudLight::Inputs inputs;
    inputs.densityPairs = density.addPasses(graph).pairs;
    inputs.boxSize = glm::dvec3(1200.0, 800.0, 1000.0);
    inputs.sunDirection = sun;
    inputs.scattering = scattering;
    for (CloudLight* light : lights) light->addPasses(graph, inputs);
    engine::executeGraphNow(context(), graph);
  }
  // Passes recorded in parts of their columns (LightSettings' pass estimates far above a frame's share): the update
  // still ends holding bit for bit what one frame computes. The costs {100, 40, 40} over 6 frames: the passes take 0.7
  // of the orders model's update (4 frames, 2 for the rays), 0.55 of the escape model's (3 frames for its 3 passes);
  // parts of about 15 and 10 ms, as many as the light's workgroup rows allow.
  void expectPartsMakeTheWholeUpdate(const GridSize& grid) {
    StaticDensity density(context(), grid, testing::blobDensity(grid), "test");
    const glm::dvec3 before = glm::normalize(glm::dvec3(0.3, 1.0, 0.2)), after = glm::normalize(glm::dvec3(-0.6, 0.5, 0.4));
    for (const MultipleScattering& model : {MultipleScattering{}, MultipleScattering::escapeModel()}) {
      Scattering scattering;
      scattering.multiple = model;
      const bool orders = model.model == ScatteringModel::Orders;
      CloudLight whole(context(), pipelines_.light, grid, {0.5, 0.0}, "whole");
      LightSettings parted{0.5, 0.0};
      parted.updateFrames = 6;
      parted.costs = {100.0, 40.0, 40.0};
      CloudLight spread(context(), pipelines_.light, grid, parted, "parted");
      frame({&whole, &spread}, density, before, scattering);
      frame({&whole, &spread}, density, after, scattering);
      int frames = 1;
      for (; spread.updating(); ++frames) frame({&spread}, density, after, scattering);
      EXPECT_EQ(frames, 6) << (orders ? "orders" : "escape");  // 2 ranges of the rays, then the passes in parts
      for (const Channel channel : {Channel::Light, Channel::OwnShare, Channel::Visibility, Channel::Orders, Channel::SkyOrders}) {
        if ((channel == Channel::Orders || channel == Channel::SkyOrders) && !orders) continue;
        EXPECT_EQ(spread.read(channel), whole.read(channel)) << (orders ? "orders" : "escape") << ", channel " << static_cast<int>(channel);
      }
    }
  }
  CloudPipelines pipelines_{context()};
};

TEST_F(LightStagesTest, TheLastFrameOfASpreadUpdateHoldsWhatOneFrameComputes) {
  const GridSize grid{40, 30, 36};  // light 20x15x18
  StaticDensity density(context(), grid, testing::blobDensity(grid), "test");
  const glm::dvec3 before = glm::normalize(glm::dvec3(0.3, 1.0, 0.2)), after = glm::normalize(glm::dvec3(-0.6, 0.5, 0.4));
  for (const MultipleScattering& model : {MultipleScattering{}, MultipleScattering::escapeModel(), MultipleScattering::octavesModel()}) {
    Scattering scattering;
    scattering.multiple = model;
    const bool escape = model.escapes(), orders = model.model == ScatteringModel::Orders;
    const char* name = orders ? "orders" : escape ? "escape" : "octaves";
    CloudLight whole(context(), pipelines_.light, grid, {0.5, 0.0}, "whole");
    LightSettings spreadSettings{0.5, 0.0};
    spreadSettings.updateFrames = 3;
    CloudLight spread(context(), pipelines_.light, grid, spreadSettings, "spread");
    frame({&whole, &spread}, density, before, scattering);
    EXPECT_EQ(spread.sweeps(), 1u) << "a first light is whole at once";
    EXPECT_FALSE(spread.updating());
    const std::vector<float> first = spread.read();
    EXPECT_EQ(first, whole.read());

    frame({&whole, &spread}, density, after, scattering);  // the sun moved: the spread update starts
    // Its units: the rays in three ranges of steps, then, in the escape models, the visibility's three passes
    // (and the orders' three): up to nine units over three frames.
    int frames = 1;
    for (; spread.updating(); ++frames) {
      EXPECT_EQ(spread.sweeps(), 1u);
      EXPECT_EQ(spread.read(), first) << "the march keeps the last complete light, frame " << frames;
      frame({&spread}, density, after, scattering);
    }
    EXPECT_EQ(frames, 3) << name << " model";
    EXPECT_EQ(spread.sweeps(), 2u);
    for (const Channel channel : {Channel::Light, Channel::OwnShare, Channel::Visibility, Channel::Orders, Channel::SkyOrders}) {
      if ((channel == Channel::Orders || channel == Channel::SkyOrders) && !orders) continue;
      EXPECT_EQ(spread.read(channel), whole.read(channel)) << name << " model, channel " << static_cast<int>(channel);
    }
    EXPECT_NE(spread.read(), first) << "the new sun's light";
  }
}

// A light shown over the frames until the next update lights the density as it will be midway through them: the
// blend taken ahead at the CA's rate (CloudLight::blendToLight), for an update in one frame and one spread over three.
TEST_F(LightStagesTest, AnUpdateLightsTheDensityAsItWillBeWhileTheLightIsShown) {
  SimulationSettings settings;
  settings.ca.size = {40, 30, 36};  // 10 steps a second
  CloudSimulation simulation(context(), pipelines_.simulation, settings, "ahead");
  simulation.runSteps(30);
  constexpr double kFrame = 1.0 / 60.0, kInterval = 0.1, kRate = 10.0;
  const glm::dvec3 sunA = glm::normalize(glm::dvec3(0.3, 1.0, 0.2)), sunB = glm::normalize(glm::dvec3(-0.6, 0.5, 0.4));
  LightSettings spreadSettings{0.5, kInterval};
  spreadSettings.updateFrames = 3;
  CloudLight ahead(context(), pipelines_.light, settings.ca.size, {0.5, kInterval}, "ahead"),
      spread(context(), pipelines_.light, settings.ca.size, spreadSettings, "spread");
  std::vector<std::unique_ptr<CloudLight>> references;
  // One frame at `seconds`: the simulation's passes, then `lights` with the CA's rate (true) or a blend given.
  auto frame = [&](double seconds, const glm::dvec3& sun, std::vector<CloudLight*> lights, std::optional<float> blend = {}) {
    float frameBlend = 0.0f;
    engine::runGraphNow(context(), [&](engine::RenderGraph& graph) {
      const DensityFrame density = simulation.addFramePasses(graph, seconds);
      frameBlend = density.blend;
      CloudLight::Inputs inputs;
      inputs.densityPairs = density.pairs;
      inputs.densityBlend = blend.value_or(density.blend);
      inputs.blendPerSecond = blend ? 0.0 : kRate;
      inputs.frameSeconds = kFrame;
      inputs.boxSize = glm::dvec3(1200.0, 800.0, 1000.0);
      inputs.sunDirection = sun;
      inputs.seconds = seconds;
      for (CloudLight* light : lights) light->addPasses(graph, inputs);
    });
    return frameBlend;
  };
  auto lightAt = [&](double seconds, const glm::dvec3& sun, float blend) {
    references.push_back(std::make_unique<CloudLight>(context(), pipelines_.light, settings.ca.size, LightSettings{0.5, kInterval}, "reference"));
    frame(seconds, sun, {references.back().get()}, blend);
    return references.back()->read();
  };
  auto largestDifference = [](const std::vector<float>& a, const std::vector<float>& b) {
    float d = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
  };
  frame(0.0, sunA, {});
  frame(0.1, sunA, {});  // a step: the pair's two states differ from here on

  // In one frame at blend 0.2: shown for this frame and the next 5 (until the next update), midway 2.5 frames on.
  const float blend = frame(0.12, sunA, {&ahead, &spread});
  ASSERT_NEAR(blend, 0.2f, 1e-5f);
  const auto expected = static_cast<float>(blend + kRate * 0.5 * (kInterval - kFrame));
  EXPECT_LE(largestDifference(ahead.read(), lightAt(0.12, sunA, expected)), 1e-6f);
  EXPECT_EQ(spread.read(), ahead.read()) << "a first light is whole at once";
  EXPECT_GT(largestDifference(ahead.read(), lightAt(0.12, sunA, blend)), 1e-3f) << "the blend of its own frame lights otherwise";

  // Spread over three frames from blend 1/6 of the next step: shown from its last frame (2 frames on) for 5 frames.
  const float start = frame(0.2 + kFrame, sunB, {&spread});
  for (uint32_t f = 2; spread.updating(); ++f) frame(0.2 + f * kFrame, sunB, {&spread});
  const auto spreadExpected = static_cast<float>(start + kRate * (2.0 * kFrame + 0.5 * (kInterval - kFrame)));
  ASSERT_LT(spreadExpected, 1.0f);
  EXPECT_LE(largestDifference(spread.read(), lightAt(0.2 + 3 * kFrame, sunB, spreadExpected)), 1e-5f);
  // At most the CA's next state: 0.9 taken ahead stops at 1.
  const float late = frame(0.29, sunB, {&ahead});
  ASSERT_GT(late + kRate * 0.5 * (kInterval - kFrame), 1.0);
  EXPECT_LE(largestDifference(ahead.read(), lightAt(0.29, sunB, 1.0f)), 1e-6f);
}

TEST_F(LightStagesTest, PassesRecordedInPartsOfTheirColumnsMakeTheWholeUpdate) {
  // A light of 20x15x18: two workgroup rows a pass, so two parts at most.
  expectPartsMakeTheWholeUpdate({40, 30, 36});
}

// An orders iteration's passes in different numbers of parts (kOrdersPassWeights): the same whole update.
TEST_F(LightStagesTest, AnOrdersZPassInMorePartsThanItsOtherPassesMakesTheWholeUpdate) {
  // A light of 40x32x36: four workgroup rows; the orders' x pass in 2 parts, the y pass in 3, the z pass in 4.
  EXPECT_EQ(ordersPartsFor(40.0, 15.0, {40, 32, 36}).axis, (std::array<uint32_t, 3>{2, 3, 4}));
  expectPartsMakeTheWholeUpdate({80, 64, 72});
}

// The passes after the rays take their share of a spread update's frames even where it is more frames than passes:
// they go in parts (a 128^3 light's six passes had been held to 6 of 16 frames where their cost asked for 10).
TEST(LightPassParts, ThePassesTakeTheirShareOfTheFramesBeyondOneAPass) {
  const LightPassCosts big{52.6, 7.0, 20.3};  // a 128^3 light's estimates: the passes 0.61 of the update
  EXPECT_EQ(passFramesOf(16, big, 3, 3, {128, 128, 128}), 10u);
  EXPECT_EQ(passFramesOf(16, big, 3, 3, {16, 8, 16}), 6u) << "one workgroup row: a frame a pass at most";
  EXPECT_EQ(passFramesOf(3, big, 3, 3, {128, 128, 128}), 2u) << "one frame left for the rays";
  EXPECT_EQ(passFramesOf(16, big, 0, 0, {128, 128, 128}), 0u) << "the octaves model: rays only";
  EXPECT_EQ(passFramesOf(8, LightPassCosts{100.0, 0.1, 0.0}, 3, 0, {128, 128, 128}), 1u) << "at least one";
}

// The z pass takes the most parts and the x pass the fewest, within what the light's workgroup rows allow.
TEST(LightPassParts, AnOrdersZPassTakesTheMostPartsWithinTheRows) {
  EXPECT_EQ(ordersPartsFor(10.0, 3.5, {128, 128, 128}).axis, (std::array<uint32_t, 3>{2, 3, 4}));
  EXPECT_EQ(ordersPartsFor(40.0, 15.0, {20, 15, 18}).axis, (std::array<uint32_t, 3>{2, 2, 2})) << "two rows";
  EXPECT_EQ(ordersPartsFor(10.0, 0.0, {128, 128, 128}).axis, (std::array<uint32_t, 3>{1, 1, 1})) << "no estimates";
  EXPECT_EQ(columnPartsFor(1.0, 3.5, {128, 128, 128}), 1u) << "cheaper than a part: whole";
  EXPECT_EQ(columnPartsFor(1000.0, 3.5, {128, 128, 128}), 16u) << "at most a part a workgroup row";
}

}  // namespace
}  // namespace clouds
