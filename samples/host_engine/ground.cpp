#include "ground.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace host {
namespace {

glm::vec3 forwardOf(const HostCamera& camera) {
  const float yaw = glm::radians(camera.yawDegrees), pitch = glm::radians(camera.pitchDegrees);
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

vkclouds::Vec3 vec3Of(const glm::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

glm::mat4 HostCamera::view() const { return glm::lookAt(position, position + forwardOf(*this), glm::vec3(0.0f, 1.0f, 0.0f)); }

glm::mat4 HostCamera::projection(float aspect) const {
  glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
  p[1][1] *= -1.0f;  // Vulkan's clip space has y down
  return p;
}

void drawGround(VkCommandBuffer cmd, const HostCamera& camera, VkExtent2D extent) {
  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const glm::mat4 viewProjection = camera.projection(aspect) * camera.view();
  const glm::mat4 inverse = glm::inverse(viewProjection);
  for (uint32_t row = 0; row < extent.height; ++row) {
    // The ray through the row's centre, from the near plane to the far plane.
    const float y = (static_cast<float>(row) + 0.5f) / static_cast<float>(extent.height) * 2.0f - 1.0f;
    glm::vec4 nearPoint = inverse * glm::vec4(0.0f, y, 0.0f, 1.0f), farPoint = inverse * glm::vec4(0.0f, y, 1.0f, 1.0f);
    const glm::vec3 from = glm::vec3(nearPoint) / nearPoint.w, to = glm::vec3(farPoint) / farPoint.w;
    if (to.y >= 0.0f) continue;  // the row's ray meets no ground before the far plane
    const float t = from.y / (from.y - to.y);
    const glm::vec3 ground = from + t * (to - from);
    const glm::vec4 clip = viewProjection * glm::vec4(ground, 1.0f);
    const float distance = glm::length(ground - camera.position);
    // Grass fading into the horizon's haze.
    const float haze = 1.0f - std::exp(-distance * 1.2e-4f);
    const glm::vec3 grass(0.10f, 0.22f, 0.06f), horizon(kSkyColor.float32[0], kSkyColor.float32[1], kSkyColor.float32[2]);
    const glm::vec3 color = glm::mix(grass, horizon * 0.9f, haze);
    VkClearAttachment attachments[2] = {};
    attachments[0].aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    attachments[0].clearValue.color = {{color.r, color.g, color.b, 1.0f}};
    attachments[1].aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
    attachments[1].clearValue.depthStencil = {std::clamp(clip.z / clip.w, 0.0f, 1.0f), 0};
    const VkClearRect rect{{{0, static_cast<int32_t>(row)}, {extent.width, 1}}, 0, 1};
    vkCmdClearAttachments(cmd, 2, attachments, 1, &rect);
  }
}

vkclouds::View cloudView(const HostCamera& camera, VkExtent2D extent, float sunAzimuthDegrees, uint64_t frame) {
  vkclouds::View view;
  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const glm::mat4 viewMatrix = camera.view(), projection = camera.projection(aspect);
  std::copy_n(glm::value_ptr(viewMatrix), 16, view.view);
  std::copy_n(glm::value_ptr(projection), 16, view.projection);
  view.cameraPosition = vec3Of(camera.position);
  view.depth = vkclouds::DepthDirection::Standard;
  view.infiniteFar = false;
  const float azimuth = glm::radians(sunAzimuthDegrees), elevation = glm::radians(30.0f);
  view.sunDirection = {std::sin(azimuth) * std::cos(elevation), std::sin(elevation), -std::cos(azimuth) * std::cos(elevation)};
  // No tonemapping in this host: radiances stay within what an 8-bit target shows.
  view.sunRadiance = {1.6f, 1.52f, 1.4f};
  view.ambientRadiance = {0.3f, 0.36f, 0.5f};
  view.hazeDensity = 6e-5f;
  view.hazeHeightFalloff = 4e-4f;
  view.hazeZenith = {0.12f, 0.25f, 0.6f};
  view.hazeHorizon = {kSkyColor.float32[0], kSkyColor.float32[1], kSkyColor.float32[2]};
  view.frameIndex = frame;
  return view;
}

}  // namespace host
