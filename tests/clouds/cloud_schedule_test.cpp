// The large-scene scheduler's logic: which boxes the view needs, and how a
// frame's update budget is handed out.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "modules/clouds/api/context_impl.h"
#include "modules/clouds/render/cloud_schedule.h"

namespace {

using clouds::WorkDemand;
using clouds::WorkGrant;

// Looking along -z from the origin, 60 degrees vertically, Vulkan's y-down clip space.
glm::mat4 viewProjection(bool reversedInfinite) {
  glm::mat4 projection = glm::perspectiveRH_ZO(glm::radians(60.0f), 16.0f / 9.0f, 1.0f, 50000.0f);
  if (reversedInfinite) {
    projection = glm::mat4(0.0f);
    projection[0][0] = 1.0f / (std::tan(glm::radians(30.0f)) * 16.0f / 9.0f);
    projection[1][1] = 1.0f / std::tan(glm::radians(30.0f));
    projection[2][3] = -1.0f;
    projection[3][2] = 1.0f;
  }
  projection[1][1] *= -1.0f;
  return projection * glm::lookAt(glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

bool seen(bool reversed, glm::dvec3 center, double side = 100.0, double maxDistance = 1e6) {
  return clouds::boxInView(viewProjection(reversed), glm::dvec3(0.0), center - 0.5 * side, glm::dvec3(side), maxDistance);
}

TEST(BoxInView, InFrontIsSeenBehindAndBesideAreNotInEitherDepthConvention) {
  for (bool reversed : {false, true}) {
    EXPECT_TRUE(seen(reversed, {0, 0, -1000})) << reversed;
    EXPECT_FALSE(seen(reversed, {0, 0, 1000})) << "behind the camera";
    EXPECT_FALSE(seen(reversed, {3000, 0, -1000})) << "far to the right";
    EXPECT_FALSE(seen(reversed, {-3000, 0, -1000})) << "far to the left";
    EXPECT_FALSE(seen(reversed, {0, 2000, -1000})) << "far above";
    EXPECT_FALSE(seen(reversed, {0, -2000, -1000})) << "far below";
    EXPECT_TRUE(seen(reversed, {0, 0, 0}, 500.0)) << "around the camera";
    EXPECT_TRUE(seen(reversed, {1000, 0, -1000}, 400.0)) << "just inside the right edge (half-width 1.03 at distance 1)";
  }
  EXPECT_TRUE(seen(false, {0, 0, -1000}, 100.0, 1000.0)) << "its near face is 950 m away";
  EXPECT_FALSE(seen(false, {0, 0, -1000}, 100.0, 900.0)) << "beyond the cull distance";
}

// Light update frames 0 (the default): an update under half the budget whole, one of half the budget or more over
// at least three frames (whole, it is its frame's spike), a large one's spread so that each frame's share stays
// within the budget, at most 16 frames; a setting of its own is kept.
TEST(LightUpdateFrames, ZeroSpreadsWhatWouldBeItsFramesSpike) {
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {32, 32, 32}, true, 4.0), 1u) << "a 64^3 cloud's light: 1.5 ms";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {32, 32, 32}, true, 4.0, clouds::LightSweepMethod::Rays, 1), 3u)
      << "1.5 ms and the orders' iteration's 0.8 ms: over half the budget";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {64, 64, 64}, true, 4.0), 3u) << "9.5 ms";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {64, 64, 64}, false, 4.0), 3u) << "6.6 ms without the visibility";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {64, 64, 64}, true, 2.0), 5u) << "9.5 ms within 2 ms a frame";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {128, 128, 128}, true, 4.0), 16u) << "74 ms: at most 16";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {96, 96, 96}, true, 4.0), 8u) << "31 ms";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {128, 128, 128}, true, 0.0), 1u) << "no budget";
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {16, 16, 16}, true, 4.0), 1u) << "a small cloud's: whole";
  EXPECT_EQ(clouds::lightUpdateFramesFor(3, {32, 32, 32}, true, 4.0), 3u);
  EXPECT_EQ(clouds::lightUpdateFramesFor(1, {128, 128, 128}, true, 4.0), 1u);
  EXPECT_EQ(clouds::lightUpdateFramesFor(0, {64, 64, 64}, true, 4.0, clouds::LightSweepMethod::Rays, 0, 4.0), 10u)
      << "a 256^3 cloud's light at 1/4: 37 ms, its cells four times as dear";
}

// A light cell's density samples: the ray step's samples, and a density beyond the caches.
TEST(LightUpdateFrames, ALargeDensityMakesALightCellDearer) {
  EXPECT_EQ(clouds::lightDensityCost({64, 64, 64}, {32, 32, 32}), 1.0);
  EXPECT_EQ(clouds::lightDensityCost({64, 64, 64}, {16, 16, 16}), 2.0) << "two samples a step";
  EXPECT_EQ(clouds::lightDensityCost({128, 128, 128}, {64, 64, 64}), 1.0);
  EXPECT_DOUBLE_EQ(clouds::lightDensityCost({256, 256, 256}, {128, 128, 128}), 2.0) << "8x the cells of 128^3";
  EXPECT_DOUBLE_EQ(clouds::lightDensityCost({256, 256, 256}, {64, 64, 64}), 4.0);
  EXPECT_NEAR(clouds::WorkCost::lightUpdate({64, 64, 64}, true, clouds::LightSweepMethod::Rays, 0, 4.0),
              0.31 + 262144 * 35e-6 * 4.0, 1e-9);
}

// The orders model's iterations: three dispatches and 15 ns a cell each at a 32^3 light, and a render-graph pass; 29 ns
// at 128^3.
TEST(WorkCost, TheOrdersAddTheirIterations) {
  const double escape = clouds::WorkCost::lightUpdate({32, 32, 32}, true);
  const double one = clouds::WorkCost::lightUpdate({32, 32, 32}, true, clouds::LightSweepMethod::Rays, 1);
  const double four = clouds::WorkCost::lightUpdate({32, 32, 32}, true, clouds::LightSweepMethod::Rays, 4);
  EXPECT_NEAR(one - escape, 32768 * 15e-6 + 3 * 0.06 + 0.1, 1e-9);
  EXPECT_NEAR(four - escape, 4 * (32768 * 15e-6 + 3 * 0.06) + 0.1, 1e-9);
  EXPECT_NEAR(clouds::ordersIterationMs({128, 128, 128}), 2097152 * 29e-6 + 3 * 0.06, 1e-9);
  EXPECT_NEAR(clouds::ordersIterationMs({64, 64, 64}), 262144 * 22e-6 + 3 * 0.06, 1e-9) << "halfway, in cells' log";
}

// What a spread update gives its passes after the rays: their share of the estimated cost. The visibility is about a
// third of an escape-model update; at a 128^3 light the visibility and an orders iteration together cost more than the
// rays, so the passes then take most of the frames.
TEST(WorkCost, TheFramesAfterTheRaysAreThePassesShareOfTheCost) {
  auto share = [](const clouds::GridSize& light, bool visibility, uint32_t iterations) {
    return clouds::lightPassEstimates(light, visibility, iterations)
        .passesShare(visibility ? clouds::LightVisibilityKernel::kPasses : 0, iterations * clouds::LightOrdersKernel::kPassesPerIteration);
  };
  EXPECT_EQ(share({32, 32, 32}, false, 0), 0.0) << "the octaves model: rays only";
  const double escape = share({32, 32, 32}, true, 0);
  EXPECT_NEAR(escape, 1.0 - (32768 * 25e-6 + 0.15) / (32768 * 35e-6 + 0.31), 1e-12);
  EXPECT_GT(share({32, 32, 32}, true, 1), escape) << "the orders' passes add to it";
  EXPECT_GT(share({32, 32, 32}, true, 4), share({32, 32, 32}, true, 1));
  EXPECT_GT(share({128, 128, 128}, true, 1), 0.5);
  EXPECT_LT(share({128, 128, 128}, true, 16), 1.0);
  // A pass's estimate: a third of the visibility's, a third of an orders iteration.
  const clouds::LightPassCosts big = clouds::lightPassEstimates({128, 128, 128}, true, 1);
  EXPECT_NEAR(big.visibilityPassMs, (2097152 * 10e-6 + 0.16) / 3.0, 1e-9);
  EXPECT_NEAR(big.ordersPassMs, clouds::ordersIterationMs({128, 128, 128}) / 3.0, 1e-12);
  EXPECT_EQ(clouds::lightPassEstimates({128, 128, 128}, true, 0).ordersPassMs, 0.0) << "the escape model has none";
}

// The per-slice baseline costs a dispatch a slice more than the rays: the longest edge's slices at most.
TEST(WorkCost, ThePerSliceSweepAddsADispatchASlice) {
  const double rays = clouds::WorkCost::lightUpdate({32, 16, 24}, true);
  const double perSlice = clouds::WorkCost::lightUpdate({32, 16, 24}, true, clouds::LightSweepMethod::PerSlice);
  EXPECT_NEAR(perSlice - rays, 32 * 0.06, 1e-9);
}

WorkDemand demand(double priority, uint32_t steps, double stepMs, bool light = false, double lightMs = 1.0) {
  WorkDemand d;
  d.priority = d.lightPriority = priority;
  d.steps = steps;
  d.stepMs = stepMs;
  d.light = light;
  d.lightMs = lightMs;
  return d;
}

TEST(GrantWork, TheBudgetGoesToTheHighestPriorityFirst) {
  const std::vector<WorkDemand> demands = {demand(1, 1, 1.0), demand(10, 1, 1.0), demand(5, 1, 1.0)};
  const std::vector<WorkGrant> grants = clouds::grantWork(demands, 2.0);
  EXPECT_EQ(grants[1].steps, 1u);
  EXPECT_EQ(grants[2].steps, 1u);
  EXPECT_EQ(grants[0].steps, 0u) << "the lowest priority waits";
}

TEST(GrantWork, NoLimitGrantsEverything) {
  const std::vector<WorkDemand> demands = {demand(1, 3, 5.0, true, 9.0), demand(2, 2, 5.0, true, 9.0)};
  for (const WorkGrant& g : clouds::grantWork(demands, 0.0)) {
    EXPECT_GT(g.steps, 1u);
    EXPECT_TRUE(g.light);
  }
}

TEST(GrantWork, ACloudLargerThanTheBudgetStillMovesOneStepAtATime) {
  const std::vector<WorkDemand> demands = {demand(1, 3, 10.0, true, 10.0), demand(0.5, 1, 0.1)};
  const std::vector<WorkGrant> grants = clouds::grantWork(demands, 1.0);
  EXPECT_EQ(grants[0].steps, 1u);
  EXPECT_FALSE(grants[0].light) << "the step spent the budget";
  EXPECT_EQ(grants[1].steps, 0u);
}

TEST(GrantWork, ANeverComputedLightRunsRegardless) {
  std::vector<WorkDemand> demands = {demand(3, 1, 1.0, true, 1.0), demand(2, 0, 1.0, true, 5.0), demand(1, 0, 1.0, true, 5.0)};
  demands[2].lightRequired = true;
  const std::vector<WorkGrant> grants = clouds::grantWork(demands, 2.5);
  EXPECT_EQ(grants[0].steps, 1u);
  EXPECT_TRUE(grants[0].light) << "step and light fit in 2.5";
  EXPECT_FALSE(grants[1].light) << "5 ms do not fit what is left";
  EXPECT_TRUE(grants[2].light) << "a cloud is never drawn without a light";
}

TEST(GrantWork, AWaitingItemOvertakesALargerOneAndStepsAndLightWaitApart) {
  // A cloud of 1000 pixels against one of 100 that waited 10 frames: 1001 against 101 * 11.
  EXPECT_GT(clouds::workPriority(100, 10), clouds::workPriority(1000, 0));
  WorkDemand big = demand(clouds::workPriority(1000, 0), 1, 1.0, true, 1.0);
  WorkDemand small = demand(clouds::workPriority(100, 0), 1, 1.0, true, 1.0);
  small.lightPriority = clouds::workPriority(100, 10);
  const std::vector<WorkGrant> grants = clouds::grantWork(std::vector<WorkDemand>{big, small}, 2.0);
  EXPECT_TRUE(grants[1].light) << "the light that waited goes first";
  EXPECT_EQ(grants[0].steps, 1u) << "then the larger cloud's step";
  EXPECT_FALSE(grants[0].light);
  EXPECT_EQ(grants[1].steps, 0u);
}

// A spread update under way goes on first, but its own cloud's due step comes before it and, where both overrun the
// budget, the share waits a frame; another cloud's step waits for it as before.
TEST(GrantWork, ACloudsDueStepComesBeforeItsOwnSpreadUpdateWhichWaitsWhenThereIsNoRoom) {
  WorkDemand big = demand(1, 1, 17.0, false, 7.0);  // a 256^3 cloud: a step and a share of its light, each over budget
  big.lightContinuing = true;
  std::vector<WorkGrant> grants = clouds::grantWork(std::vector<WorkDemand>{big}, 4.0);
  EXPECT_EQ(grants[0].steps, 1u);
  EXPECT_TRUE(grants[0].lightPaused);
  grants = clouds::grantWork(std::vector<WorkDemand>{big}, 30.0);
  EXPECT_EQ(grants[0].steps, 1u);
  EXPECT_FALSE(grants[0].lightPaused) << "both fit";
  grants = clouds::grantWork(std::vector<WorkDemand>{big}, 0.0);
  EXPECT_FALSE(grants[0].lightPaused) << "no limit";
  WorkDemand lit = big;
  lit.steps = 0;
  const WorkDemand other = demand(10, 1, 1.0);
  grants = clouds::grantWork(std::vector<WorkDemand>{lit, other}, 4.0);
  EXPECT_FALSE(grants[0].lightPaused) << "no step of its own: its share goes on";
  EXPECT_EQ(grants[1].steps, 0u) << "another cloud's step waits for the share";
  WorkDemand ahead = lit;
  ahead.stepAhead = true;  // half a step, 8.5 ms, runs ahead this frame
  grants = clouds::grantWork(std::vector<WorkDemand>{ahead}, 4.0);
  EXPECT_TRUE(grants[0].lightPaused) << "the step's part run ahead and the share do not fit";
  grants = clouds::grantWork(std::vector<WorkDemand>{ahead}, 16.0);
  EXPECT_FALSE(grants[0].lightPaused) << "they fit";
}

TEST(LevelOfDetail, FallsInProportionBelowThePixelsPerCellToTheMinimum) {
  // 100 m cells at 10 km through cot(fovY/2) = 2 on 1000 lines: 100 / 10000 * 2 * 500 = 10 pixels a cell.
  EXPECT_DOUBLE_EQ(clouds::levelOfDetail(100, 10000, 2, 1000, 2.0, 0.25), 1.0);
  EXPECT_DOUBLE_EQ(clouds::levelOfDetail(100, 100000, 2, 1000, 2.0, 0.25), 0.5) << "1 pixel a cell of 2";
  EXPECT_DOUBLE_EQ(clouds::levelOfDetail(100, 1000000, 2, 1000, 2.0, 0.25), 0.25) << "never below the minimum";
  EXPECT_DOUBLE_EQ(clouds::levelOfDetail(100, 100000, 2, 1000, 0.0, 0.25), 1.0) << "off";
  EXPECT_DOUBLE_EQ(clouds::levelOfDetail(100, 0, 2, 1000, 2.0, 0.25), 1.0) << "inside the box";
}

TEST(WorkCost, GrowsWithCellsAndDispatches) {
  EXPECT_GT(clouds::WorkCost::caStep({64, 64, 64}), clouds::WorkCost::caStep({32, 32, 32}));
  // 32 slices of a 32^3 light volume: the dispatches dominate (60 us each).
  EXPECT_NEAR(clouds::WorkCost::lightUpdate({32, 32, 32}, false), 0.15 + 32768 * 25e-6, 1e-9);
  EXPECT_NEAR(clouds::WorkCost::lightUpdate({32, 32, 32}, true), 0.31 + 32768 * 35e-6, 1e-9);
}

TEST(PassTimesByKind, SumsEveryCloudsPassesOfAKindWithTheirCount) {
  const std::vector<engine::ScopeTime> scopes = {
      {"cloud 1 ca step", 1.0}, {"cloud 12 ca step", 2.0}, {"cloud 3 light sweep", 4.0}, {"clouds", 0.5}, {"cloud x y", 1.0}};
  const std::vector<vkclouds::PassTime> kinds = clouds::api::passTimesByKind(scopes);
  ASSERT_EQ(kinds.size(), 4u);
  EXPECT_EQ(kinds[0].name, "ca step");
  EXPECT_DOUBLE_EQ(kinds[0].milliseconds, 3.0);
  EXPECT_EQ(kinds[0].count, 2u);
  EXPECT_EQ(kinds[1].name, "light sweep");
  EXPECT_EQ(kinds[2].name, "clouds") << "the march of all clouds is one pass";
  EXPECT_EQ(kinds[3].name, "cloud x y") << "not a cloud's pass: kept whole";
}

}  // namespace
