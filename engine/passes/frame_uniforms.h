#pragma once
// The per-frame uniform block (camera, sun, sky) and the host-visible buffer
// that carries it. With one frame in flight the host rewrites it after the
// previous frame's fence, so it needs no render-graph tracking.
#include <vulkan/vulkan.h>

#include "engine/gpu/buffer.h"
#include "engine/scene/camera.h"
#include "engine/scene/environment.h"
#include "shared/engine_interface.h"

namespace engine {

class GpuContext;

// Width over height of a viewport.
inline float aspectOf(VkExtent2D extent) { return static_cast<float>(extent.width) / static_cast<float>(extent.height); }

shared::FrameUniforms makeFrameUniforms(const Camera& camera, const Environment& environment, VkExtent2D viewport,
                                        double seconds, uint64_t frameIndex);

class FrameUniformBuffer {
 public:
  explicit FrameUniformBuffer(GpuContext& context);
  void write(const shared::FrameUniforms& uniforms);
  VkBuffer get() const { return buffer_.get(); }

 private:
  Buffer buffer_;
};

}  // namespace engine
