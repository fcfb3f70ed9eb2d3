#pragma once
// Tonemap: exposure, the ACES filmic curve, sRGB encoding and a fixed dither,
// from the HDR target into the output (swapchain or readback image).
#include "engine/gpu/device_handle.h"
#include "engine/gpu/pipeline.h"
#include "engine/graph/render_graph.h"

namespace engine {

struct TonemapSettings {
  float exposure = 1.0f;
  bool dither = true;
};

class TonemapPass {
 public:
  TonemapPass(GpuContext& context, VkFormat outputFormat);
  ImageHandle add(RenderGraph& graph, ImageHandle hdr, ImageHandle output, const TonemapSettings& settings) const;

 private:
  Pipeline pipeline_;
  DeviceHandle<VkSampler> sampler_;
  bool encodeInShader_;
};

// True for formats the hardware encodes to sRGB on store.
bool isSrgbFormat(VkFormat format);

}  // namespace engine
