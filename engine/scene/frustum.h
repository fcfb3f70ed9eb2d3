#pragma once
// View-frustum culling of world-space boxes, level-of-detail choice, and the
// draw order that follows: lavapipe is bound by triangle setup, so what the
// camera cannot see is never submitted, distant objects are drawn at their
// coarser levels, and the rest near to far so the depth test rejects hidden
// fragments before they are shaded.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace engine {

struct Camera;
struct LodGroup;
struct Primitive;

class Frustum {
 public:
  // The planes of a Vulkan clip space (0 <= z <= w). With the engine's
  // reversed-Z infinite projection the far plane never rejects anything.
  explicit Frustum(const glm::mat4& viewProjection);

  // False only when the box lies wholly outside one plane (conservative:
  // a box just past a corner may still count as visible).
  bool intersects(const glm::vec3& boxMin, const glm::vec3& boxMax) const;

 private:
  std::array<glm::vec4, 6> planes_;  // inside where dot(plane.xyz, p) + plane.w >= 0
};

// What culling and the choice of levels need of a camera.
struct ViewPoint {
  glm::mat4 viewProjection{1.0f};
  glm::vec3 eye{0.0f};
  float cotHalfFovY = 1.0f;  // cot(fovY / 2)
  float aspect = 1.0f;       // width / height
  float viewportHeight = 0.0f;  // pixels; 0: unknown (levels ignore LodGroup::viewportHeight)
  float detail = 1.0f;       // scales the screen coverage: above 1 keeps finer levels further away
};

ViewPoint viewPointOf(const Camera& camera, glm::vec2 viewport, float detail);

// Indices of the primitives to draw: in the frustum, and of the level their
// group's screen coverage selects (engine/scene/level_of_detail.h), nearest
// first (by the distance from the eye to the box, 0 inside it).
std::vector<uint32_t> visibleFrontToBack(const std::vector<Primitive>& primitives, const std::vector<LodGroup>& groups,
                                         const ViewPoint& view);

}  // namespace engine
