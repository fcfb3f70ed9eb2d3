#include "modules/clouds/render/cloud_orientation.h"

#include <cmath>

#include "shared/cloud_render_interface.h"

namespace clouds {
namespace {

// The shaders' map as density = M uvw + b; M permutes and flips axes, so M's inverse is its transpose.
struct Affine {
  glm::dmat3 m{1.0};
  glm::dvec3 b{0.0};
};

Affine affineOf(uint32_t orientation) {
  Affine a;
  a.b = glm::dvec3(shared::densityCoordinates(glm::vec3(0.0f), orientation));
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 unit(0.0f);
    unit[axis] = 1.0f;
    a.m[axis] = glm::dvec3(shared::densityDirection(unit, orientation));  // column `axis`
  }
  return a;
}

}  // namespace

GridSize orientedGrid(const GridSize& density, uint32_t orientation) {
  return orientation & 1u ? GridSize{density.z, density.y, density.x} : density;
}

glm::dvec3 densityCoordinates(const glm::dvec3& uvw, uint32_t orientation) {
  const Affine a = affineOf(orientation);
  return a.m * uvw + a.b;
}

glm::dvec3 worldCoordinates(const glm::dvec3& densityUvw, uint32_t orientation) {
  const Affine a = affineOf(orientation);
  return glm::transpose(a.m) * (densityUvw - a.b);
}

}  // namespace clouds
