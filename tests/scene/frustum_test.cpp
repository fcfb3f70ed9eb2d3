#include "engine/scene/frustum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/scene/camera.h"
#include "engine/scene/level_of_detail.h"
#include "engine/scene/mesh.h"

namespace engine {
namespace {

// The engine's camera at the origin, looking along -z, 60 degrees vertically, 16:9.
glm::mat4 originCamera() {
  Camera camera;
  camera.position = glm::vec3(0.0f);
  camera.yawDegrees = 0.0f;
  camera.pitchDegrees = 0.0f;
  return camera.projection(16.0f / 9.0f) * camera.view();
}

ViewPoint originView(float detail = 1.0f, float viewportHeight = 0.0f) {
  return {originCamera(), glm::vec3(0.0f), 1.0f / std::tan(glm::radians(30.0f)), 16.0f / 9.0f, viewportHeight, detail};
}

Primitive box(glm::vec3 centre, float halfSize, int32_t group = -1, uint32_t level = 0) {
  Primitive p;
  p.lodGroup = group;
  p.lodLevel = level;
  p.boundsMin = centre - glm::vec3(halfSize);
  p.boundsMax = centre + glm::vec3(halfSize);
  return p;
}

TEST(FrustumTest, KeepsWhatIsInViewAndDropsWhatIsBehindOrBeside) {
  const Frustum frustum(originCamera());
  EXPECT_TRUE(frustum.intersects(glm::vec3(-1, -1, -11), glm::vec3(1, 1, -9)));          // ahead
  EXPECT_TRUE(frustum.intersects(glm::vec3(-1, -1, -1e6f), glm::vec3(1, 1, -1e6f + 1)));  // far ahead: no far plane
  EXPECT_FALSE(frustum.intersects(glm::vec3(-1, -1, 9), glm::vec3(1, 1, 11)));            // behind
  EXPECT_FALSE(frustum.intersects(glm::vec3(30, -1, -11), glm::vec3(32, 1, -9)));         // right of the view
  EXPECT_FALSE(frustum.intersects(glm::vec3(-32, -1, -11), glm::vec3(-30, 1, -9)));       // left
  EXPECT_FALSE(frustum.intersects(glm::vec3(-1, 10, -11), glm::vec3(1, 12, -9)));         // above
  EXPECT_FALSE(frustum.intersects(glm::vec3(-1, -12, -11), glm::vec3(1, -10, -9)));       // below
  // tan(30 deg) * 16/9 = 1.03: at 10 m ahead the view reaches 10.3 m to the side.
  EXPECT_TRUE(frustum.intersects(glm::vec3(10.0f, -1, -11), glm::vec3(12, 1, -9)));
  EXPECT_FALSE(frustum.intersects(glm::vec3(10.5f, -1, -10.1f), glm::vec3(12, 1, -9.9f)));
  EXPECT_TRUE(frustum.intersects(glm::vec3(-100, -100, -100), glm::vec3(100, 100, 100)));  // around the camera
}

TEST(FrustumTest, VisiblePrimitivesComeNearestFirst) {
  const std::vector<Primitive> primitives = {box({0, 0, -50}, 1), box({0, 0, 20}, 1), box({0, 0, -5}, 1),
                                             box({0, 0, -20}, 1), box({0, 0, 0}, 2)};
  const std::vector<uint32_t> order = visibleFrontToBack(primitives, {}, originView());
  EXPECT_EQ(order, (std::vector<uint32_t>{4, 2, 3, 0}));  // the one holding the camera first, the one behind gone
}

TEST(LevelOfDetail, ScreenCoverageIsTheShareOfTheViewportsArea) {
  // A sphere whose angular radius reaches the top of a 90 degree view covers pi / 4 / aspect of it.
  EXPECT_NEAR(screenCoverage(1.0f, std::sqrt(2.0f), 1.0f, 1.0f), std::numbers::pi / 4.0, 1e-6);
  EXPECT_NEAR(screenCoverage(1.0f, std::sqrt(2.0f), 1.0f, 2.0f), std::numbers::pi / 8.0, 1e-6);
  EXPECT_NEAR(screenCoverage(1.0f, std::sqrt(101.0f), 1.0f, 1.0f), std::numbers::pi / 400.0, 1e-7);  // tan = 1/10
  EXPECT_EQ(screenCoverage(5.0f, 3.0f, 1.0f, 1.0f), 1.0f);  // the eye inside
  EXPECT_EQ(screenCoverage(1.0f, 1.0001f, 1.0f, 1.0f), 1.0f);  // more than the whole view
}

TEST(LevelOfDetail, TheFirstLevelWhoseThresholdIsReachedIsDrawn) {
  const std::vector<float> thresholds = {0.1f, 0.01f, 0.001f};
  EXPECT_EQ(selectLevel(thresholds, 1.0f), 0);
  EXPECT_EQ(selectLevel(thresholds, 0.1f), 0);
  EXPECT_EQ(selectLevel(thresholds, 0.05f), 1);
  EXPECT_EQ(selectLevel(thresholds, 0.002f), 2);
  EXPECT_EQ(selectLevel(thresholds, 0.0005f), -1);  // below the last: not drawn
  EXPECT_EQ(selectLevel(std::vector<float>{0.1f, 0.0f}, 0.0f), 1);
}

TEST(LevelOfDetail, DistantGroupsDrawCoarserLevelsAndDetailMovesTheSwitch) {
  // One object in three levels, ahead of the camera; radius sqrt(3) of a unit box.
  std::vector<LodGroup> groups(1);
  groups[0].coverage = {0.05f, 0.005f, 0.0f};
  auto drawnLevel = [&](float distance, float detail, float viewportHeight = 0.0f) {
    groups[0].boundsMin = glm::vec3(-1, -1, -distance - 1);
    groups[0].boundsMax = glm::vec3(1, 1, -distance + 1);
    const glm::vec3 centre(0, 0, -distance);
    const std::vector<Primitive> levels = {box(centre, 1, 0, 0), box(centre, 1, 0, 1), box(centre, 1, 0, 2), box(centre, 1)};
    const std::vector<uint32_t> order = visibleFrontToBack(levels, groups, originView(detail, viewportHeight));
    EXPECT_EQ(order.size(), 2u) << distance;  // one level and the primitive outside any group
    return order.empty() ? -1 : static_cast<int>(order.front() == 3 ? order.back() : order.front());
  };
  // Coverage of the box's sphere: pi (sqrt(3) cot30 / d)^2 / (4 aspect) ~ 3.97 / d^2.
  EXPECT_EQ(drawnLevel(5.0f, 1.0f), 0);    // 0.16
  EXPECT_EQ(drawnLevel(20.0f, 1.0f), 1);   // 0.0099
  EXPECT_EQ(drawnLevel(100.0f, 1.0f), 2);  // 0.0004
  EXPECT_EQ(drawnLevel(20.0f, 10.0f), 0);  // detail 10 keeps the finest level out to ~28
  EXPECT_EQ(drawnLevel(10.0f, 1.0f), 1);   // 0.04
  EXPECT_EQ(drawnLevel(10.0f, 0.1f), 2);   // detail 0.1 switches to the coarsest level at ~9

  // Thresholds set for 720 lines: a level's pixel error halves on 360 lines,
  // so the coarser level is good enough from half the distance (the switch to level 1 moves from ~8.9 to ~4.5).
  groups[0].viewportHeight = 720.0f;
  EXPECT_EQ(drawnLevel(7.0f, 1.0f, 720.0f), 0);
  EXPECT_EQ(drawnLevel(7.0f, 1.0f, 360.0f), 1);
  EXPECT_EQ(drawnLevel(7.0f, 1.0f, 1440.0f), 0);
  EXPECT_EQ(drawnLevel(14.0f, 1.0f, 1440.0f), 0);  // the switch moves out to ~17.8
  EXPECT_EQ(drawnLevel(7.0f, 1.0f), 0) << "an unknown viewport height leaves the thresholds as they are";
}

}  // namespace
}  // namespace engine
