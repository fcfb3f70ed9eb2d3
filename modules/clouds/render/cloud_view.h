#pragma once
// The host's view as the clouds' passes use it: matrices, the depth
// convention, the sun and sky light the host gives (the module knows no sky
// model), and the uniform block the shaders read (CloudViewUniforms).
#include <vulkan/vulkan.h>

#include <cstdint>

#include <glm/glm.hpp>

#include "shared/cloud_render_interface.h"

namespace clouds {

// How the host's depth buffer maps distance: reversed (1 at the near plane)
// or standard (0 at the near plane), with a finite or an infinite far plane.
struct DepthConvention {
  bool reversed = true;
  bool infiniteFar = true;
  float nearDepth() const { return reversed ? 1.0f : 0.0f; }
  float farDepth() const { return reversed ? 0.0f : 1.0f; }
};

// Aerial perspective over the clouds: density per metre at height 0, thinning
// by exp(-height * heightFalloff), towards a horizon-to-zenith radiance.
struct Haze {
  double density = 0.0;
  double heightFalloff = 0.0;
  glm::dvec3 zenith{0.0};
  glm::dvec3 horizon{0.0};
};

struct CloudView {
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};  // to Vulkan clip space: x right, y down, depth in [0, 1]
  glm::dvec3 cameraPosition{0.0};
  DepthConvention depth;
  glm::dvec3 sunDirection{0.0, 1.0, 0.0};  // unit, towards the sun
  glm::dvec3 sunRadiance{1.0};             // E / pi
  glm::dvec3 ambientRadiance{0.0};
  Haze haze;
  uint64_t frameIndex = 0;  // moves the march's jitter along

  glm::mat4 viewProjection() const { return glm::mat4(projection * view); }
};

shared::CloudViewUniforms viewUniformsOf(const CloudView& view);

}  // namespace clouds
