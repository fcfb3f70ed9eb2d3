#pragma once
// View-frustum culling of world-space boxes, and the draw order that follows
// from it: lavapipe is bound by triangle setup, so what the camera cannot see
// is never submitted, and what it can see is drawn near to far so the depth
// test rejects hidden fragments before they are shaded.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace engine {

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

// Indices of the primitives whose bounds intersect the frustum, nearest
// first (by the distance from `eye` to the box, 0 inside it).
std::vector<uint32_t> visibleFrontToBack(const std::vector<Primitive>& primitives, const Frustum& frustum,
                                         const glm::vec3& eye);

}  // namespace engine
