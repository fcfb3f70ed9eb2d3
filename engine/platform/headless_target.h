#pragma once
// Offscreen output: an RGBA8 image that a readback pass copies into a
// host-visible buffer, for PNG files and tests.
#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/platform/png.h"
#include "engine/platform/render_target.h"

namespace engine {

class GpuContext;

class HeadlessTarget final : public RenderTarget {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;  // the tonemap encodes sRGB itself

  HeadlessTarget(GpuContext& context, VkExtent2D extent);

  VkExtent2D extent() const override { return extent_; }
  VkFormat format() const override { return kFormat; }
  bool acquire() override { return true; }
  ImageHandle importOutput(RenderGraph& graph) override;
  void addOutputPass(RenderGraph& graph, ImageHandle output) override;
  SubmitSync submitSync() const override { return {}; }
  void finishFrame() override {}

  // The last frame's pixels; call once its fence signalled (FrameRecorder::finish).
  Rgba8Image pixels() const;

 private:
  VkExtent2D extent_;
  Image image_;
  ResourceState imageState_;
  Buffer readback_;
  ResourceState readbackState_;
};

}  // namespace engine
