#pragma once
// A light target outside any render graph, for tools and tests that record
// LightSweepKernel directly: the image the rays write (kept in GENERAL), the
// buffer the per-slice sweep writes, both readable afterwards, the rays'
// carry between ranges of steps, and the orders model's sky image (GENERAL).
#include <string>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "modules/clouds/light/light_gpu.h"

namespace clouds {

class OwnedLightTarget {
 public:
  OwnedLightTarget(engine::GpuContext& context, const GridSize& size, const std::string& name);
  LightTarget target() const { return {image_.view(), buffer_.get(), texels_.get(), carry_.get()}; }
  // After the work that wrote them: the four floats (light, own share, visibility, 0) of every cell, x fastest, as
  // `method` left them.
  std::vector<float> read(LightSweepMethod method);
  // LightOrdersKernel's sky orders (kSkyOrdersFormat), and after the work that wrote them, their floats.
  VkImageView skyImage() const { return sky_.view(); }
  std::vector<float> readSky();

 private:
  engine::GpuContext& context_;
  engine::Image image_;
  engine::Buffer buffer_;
  engine::DeviceHandle<VkBufferView> texels_;
  engine::Buffer carry_;  // rays recorded in ranges of steps
  engine::Image sky_;
};

}  // namespace clouds
