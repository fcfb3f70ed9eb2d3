#pragma once
// The host's own scene: a camera with a standard depth buffer (0 near, 1 at a
// finite far plane), a sky colour and an endless ground plane. The ground is
// drawn as one depth-and-colour clear per pixel row: with no camera roll a
// plane's depth is constant along a row, so the depth buffer holds the exact
// plane, and this host needs no shader compiler to build.
#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "vkclouds/vkclouds.h"

namespace host {

struct HostCamera {
  glm::vec3 position{0.0f, 120.0f, 0.0f};
  float yawDegrees = 0.0f;    // 0: looking towards -z
  float pitchDegrees = 8.0f;  // up
  float fovYDegrees = 60.0f;
  float nearPlane = 0.5f, farPlane = 40000.0f;

  glm::mat4 view() const;
  // Vulkan clip space (y down), depth 0 at the near plane and 1 at the far plane.
  glm::mat4 projection(float aspect) const;
};

// The sky's linear colour at the horizon, what the host clears colour to.
inline constexpr VkClearColorValue kSkyColor{{0.30f, 0.45f, 0.72f, 1.0f}};

// Inside dynamic rendering of (extent) with the colour and depth attachments cleared to the sky and 1.
void drawGround(VkCommandBuffer cmd, const HostCamera& camera, VkExtent2D extent);

// The view the clouds module needs of this host: the same matrices, standard finite depth,
// the sun at `sunAzimuthDegrees`, sky light and haze matching the host's sky.
vkclouds::View cloudView(const HostCamera& camera, VkExtent2D extent, float sunAzimuthDegrees, uint64_t frame);

}  // namespace host
