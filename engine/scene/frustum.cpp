#include "engine/scene/frustum.h"

#include <algorithm>
#include <utility>

#include "engine/scene/camera.h"
#include "engine/scene/level_of_detail.h"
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

ViewPoint viewPointOf(const Camera& camera, glm::vec2 viewport, float detail) {
  const float aspect = viewport.x / viewport.y;
  return {camera.projection(aspect) * camera.view(), camera.position, camera.cotHalfFovY(), aspect, viewport.y, detail};
}

std::vector<uint32_t> visibleFrontToBack(const std::vector<Primitive>& primitives, const std::vector<LodGroup>& groups,
                                         const ViewPoint& view) {
  const Frustum frustum(view.viewProjection);
  std::vector<int> levels(groups.size());  // the level each group draws (-1: none)
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const glm::vec3 centre = (groups[g].boundsMin + groups[g].boundsMax) * 0.5f;
    const float radius = boundingRadius(groups[g].boundsMin, groups[g].boundsMax);
    // A level's pixel error grows with the viewport's height: on a screen of
    // h lines it matches that of the reference height h_ref at distance
    // d h_ref / h, so that is the distance its thresholds are read at.
    float distance = glm::length(centre - view.eye);
    if (groups[g].viewportHeight > 0.0f && view.viewportHeight > 0.0f)
      distance *= groups[g].viewportHeight / view.viewportHeight;
    const float coverage = screenCoverage(radius, distance, view.cotHalfFovY, view.aspect);
    levels[g] = selectLevel(groups[g].coverage, coverage * view.detail);
  }
  std::vector<std::pair<float, uint32_t>> visible;
  for (uint32_t i = 0; i < primitives.size(); ++i) {
    const Primitive& p = primitives[i];
    if (p.lodGroup >= 0 && levels[p.lodGroup] != static_cast<int>(p.lodLevel)) continue;
    if (!frustum.intersects(p.boundsMin, p.boundsMax)) continue;
    const glm::vec3 nearest = glm::clamp(view.eye, p.boundsMin, p.boundsMax);
    visible.emplace_back(glm::dot(nearest - view.eye, nearest - view.eye), i);
  }
  std::stable_sort(visible.begin(), visible.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<uint32_t> order;
  order.reserve(visible.size());
  for (const auto& [distance, index] : visible) order.push_back(index);
  return order;
}

}  // namespace engine
