#include "engine/passes/frame_uniforms.h"

#include <cmath>
#include <cstring>

namespace engine {

shared::FrameUniforms makeFrameUniforms(const Camera& camera, const Environment& environment, VkExtent2D viewport,
                                        double seconds, uint64_t frameIndex) {
  shared::FrameUniforms u{};
  const float aspect = aspectOf(viewport);
  // Rendering relative to the camera would be needed beyond ~100 km; at
  // vkclouds' scales float world coordinates are precise enough.
  u.viewProjection = camera.projection(aspect) * camera.view();
  u.inverseViewProjection = glm::inverse(u.viewProjection);
  u.cameraPosition = glm::vec4(camera.position, 1.0f);
  u.cameraForward = glm::vec4(camera.forward(), camera.nearPlane);
  u.sunDirection = glm::vec4(environment.sunDirection(), std::cos(glm::radians(environment.sunAngularRadiusDegrees)));
  u.sunRadiance = glm::vec4(environment.sunRadiance(), 0.0f);
  u.skyZenith = glm::vec4(environment.skyZenith, 0.0f);
  u.skyHorizon = glm::vec4(environment.skyHorizon, 0.0f);
  const float width = static_cast<float>(viewport.width), height = static_cast<float>(viewport.height);
  u.viewport = glm::vec4(width, height, 1.0f / width, 1.0f / height);
  u.fog = glm::vec4(environment.fogDensity, environment.fogHeightFalloff, 0.0f, 0.0f);
  u.time = glm::vec4(static_cast<float>(seconds), static_cast<float>(frameIndex), 0.0f, 0.0f);
  return u;
}

FrameUniformBuffer::FrameUniformBuffer(GpuContext& context)
    : buffer_(context, {sizeof(shared::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::HostUpload},
              "frame uniforms") {}

void FrameUniformBuffer::write(const shared::FrameUniforms& uniforms) {
  std::memcpy(buffer_.mapped(), &uniforms, sizeof(uniforms));
}

}  // namespace engine
