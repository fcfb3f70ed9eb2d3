#pragma once
// The light and sky of a scene: a sun, an analytic sky gradient and aerial
// perspective. Shared by every pass through FrameUniforms.
#include <glm/glm.hpp>

namespace engine {

struct Environment {
  float sunAzimuthDegrees = 135.0f;
  float sunElevationDegrees = 35.0f;
  glm::vec3 sunColor{1.0f, 0.96f, 0.9f};
  float sunIntensity = 2.2f;           // radiance scale of sunColor
  float sunAngularRadiusDegrees = 0.27f;
  glm::vec3 skyZenith{0.07f, 0.17f, 0.48f};
  glm::vec3 skyHorizon{0.42f, 0.55f, 0.75f};
  float fogDensity = 0.00006f;         // aerial perspective per metre at sea level
  float fogHeightFalloff = 0.0004f;    // per metre of height

  glm::vec3 sunDirection() const;
  glm::vec3 sunRadiance() const { return sunColor * sunIntensity; }
};

}  // namespace engine
