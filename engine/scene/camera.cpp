#include "engine/scene/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace engine {

glm::vec3 directionFromAngles(float azimuthDegrees, float elevationDegrees) {
  const float azimuth = glm::radians(azimuthDegrees), elevation = glm::radians(elevationDegrees);
  return {std::sin(azimuth) * std::cos(elevation), std::sin(elevation), -std::cos(azimuth) * std::cos(elevation)};
}

glm::vec3 Camera::forward() const { return directionFromAngles(yawDegrees, pitchDegrees); }

glm::vec3 Camera::right() const { return glm::normalize(glm::cross(forward(), glm::vec3(0.0f, 1.0f, 0.0f))); }

glm::mat4 Camera::view() const { return glm::lookAt(position, position + forward(), glm::vec3(0.0f, 1.0f, 0.0f)); }

float Camera::cotHalfFovY() const { return 1.0f / std::tan(glm::radians(fovYDegrees) * 0.5f); }

glm::mat4 Camera::projection(float aspect) const {
  const float f = cotHalfFovY();
  glm::mat4 p(0.0f);
  p[0][0] = f / aspect;
  p[1][1] = -f;  // Vulkan's clip space has y down
  p[2][2] = 0.0f;
  p[2][3] = -1.0f;
  p[3][2] = nearPlane;  // z_clip = near, w_clip = -z_view: depth = near / distance
  return p;
}

}  // namespace engine
