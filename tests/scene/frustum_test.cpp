#include "engine/scene/frustum.h"

#include <gtest/gtest.h>

#include "engine/scene/camera.h"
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

Primitive box(glm::vec3 centre, float halfSize) {
  Primitive p;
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
  const std::vector<uint32_t> order = visibleFrontToBack(primitives, Frustum(originCamera()), glm::vec3(0.0f));
  EXPECT_EQ(order, (std::vector<uint32_t>{4, 2, 3, 0}));  // the one holding the camera first, the one behind gone
}

}  // namespace
}  // namespace engine
