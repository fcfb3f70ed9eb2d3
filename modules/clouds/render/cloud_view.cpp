#include "modules/clouds/render/cloud_view.h"

namespace clouds {

shared::CloudViewUniforms viewUniformsOf(const CloudView& view) {
  shared::CloudViewUniforms u{};
  const glm::dmat4 viewProjection = view.projection * view.view;
  u.viewProjection = glm::mat4(viewProjection);
  u.inverseViewProjection = glm::mat4(glm::inverse(viewProjection));  // inverted in double: a far plane at infinity
  u.cameraPosition = glm::vec4(glm::vec3(view.cameraPosition), 1.0f);
  // Clip w = s * view z with s = +-1 (a perspective projection, checked when the view is taken): the camera looks
  // along view-space s z, and depth d = (A z + B) / (s z) gives the distance along it as B / (d - s A).
  const double s = view.projection[2][3];
  u.cameraForward = glm::vec4(glm::vec3(glm::normalize(s * glm::dvec3(view.view[0][2], view.view[1][2], view.view[2][2]))), 0.0f);
  u.depthToDistance = glm::vec4(static_cast<float>(-s * view.projection[2][2]), static_cast<float>(view.projection[3][2]), 0.0f, 0.0f);
  u.depth = glm::vec4(view.depth.nearDepth(), view.depth.farDepth(), view.depth.reversed ? 1.0f : 0.0f, 0.0f);
  u.sunDirection = glm::vec4(glm::vec3(glm::normalize(view.sunDirection)), 0.0f);
  u.sunRadiance = glm::vec4(glm::vec3(view.sunRadiance), 0.0f);
  u.ambientRadiance = glm::vec4(glm::vec3(view.ambientRadiance), 0.0f);
  u.hazeZenith = glm::vec4(glm::vec3(view.haze.zenith), static_cast<float>(view.haze.density));
  u.hazeHorizon = glm::vec4(glm::vec3(view.haze.horizon), static_cast<float>(view.haze.heightFalloff));
  u.marchPixels = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);  // every pixel (temporal reprojection sets its own)
  return u;
}

}  // namespace clouds
