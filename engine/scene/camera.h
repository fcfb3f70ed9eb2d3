#pragma once
// A perspective camera with reversed-Z and an infinite far plane (depth 1 at
// the near plane, 0 at infinity), which keeps depth precise from a metre to
// a hundred kilometres. Engine axes: x lateral, y up, z towards the viewer
// at yaw 0 (the camera then looks along -z).
#include <glm/glm.hpp>

namespace engine {

struct Camera {
  glm::vec3 position{-250.0f, 160.0f, 1900.0f};
  float yawDegrees = 0.0f;    // rotation about +y; positive turns right
  float pitchDegrees = 4.0f;  // positive looks up, within (-90, 90)
  float fovYDegrees = 60.0f;
  float nearPlane = 0.5f;

  glm::vec3 forward() const;
  glm::vec3 right() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  float cotHalfFovY() const;  // cot(fovY / 2): the projection's vertical scale
};

// A unit vector from azimuth (degrees clockwise from -z, seen from above) and
// elevation (degrees above the horizon).
glm::vec3 directionFromAngles(float azimuthDegrees, float elevationDegrees);

}  // namespace engine
