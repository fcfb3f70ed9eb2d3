#include "engine/scene/frustum.h"

#include <algorithm>
#include <utility>

#include "engine/scene/mesh.h"

namespace engine {

Frustum::Frustum(const glm::mat4& viewProjection) {
  const glm::mat4 m = glm::transpose(viewProjection);  // m[i] is row i of the matrix
  planes_ = {m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[2], m[3] - m[2]};
}

bool Frustum::intersects(const glm::vec3& boxMin, const glm::vec3& boxMax) const {
  for (const glm::vec4& plane : planes_) {
    // The box corner furthest along the plane's normal.
    const glm::vec3 corner = glm::mix(boxMin, boxMax, glm::step(glm::vec3(0.0f), glm::vec3(plane)));
    if (glm::dot(glm::vec3(plane), corner) + plane.w < 0.0f) return false;
  }
  return true;
}

std::vector<uint32_t> visibleFrontToBack(const std::vector<Primitive>& primitives, const Frustum& frustum,
                                         const glm::vec3& eye) {
  std::vector<std::pair<float, uint32_t>> visible;
  for (uint32_t i = 0; i < primitives.size(); ++i) {
    const Primitive& p = primitives[i];
    if (!frustum.intersects(p.boundsMin, p.boundsMax)) continue;
    const glm::vec3 nearest = glm::clamp(eye, p.boundsMin, p.boundsMax);
    visible.emplace_back(glm::dot(nearest - eye, nearest - eye), i);
  }
  std::stable_sort(visible.begin(), visible.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<uint32_t> order;
  order.reserve(visible.size());
  for (const auto& [distance, index] : visible) order.push_back(index);
  return order;
}

}  // namespace engine
