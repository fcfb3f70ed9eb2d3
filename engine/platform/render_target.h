#pragma once
// Where a frame goes: a window's swapchain or an offscreen image read back
// to the host. The frame's graph is the same for both; only the imported
// output image and the final pass (present or readback) differ.
#include <vulkan/vulkan.h>

#include "engine/graph/render_graph.h"
#include "engine/platform/frame_recorder.h"

namespace engine {

class RenderTarget {
 public:
  virtual ~RenderTarget() = default;
  virtual VkExtent2D extent() const = 0;
  virtual VkFormat format() const = 0;
  // Prepares the next output image; false when nothing can be drawn this
  // frame (a minimised window, a swapchain being recreated).
  virtual bool acquire() = 0;
  // Imports the output image into this frame's graph.
  virtual ImageHandle importOutput(RenderGraph& graph) = 0;
  // Adds the last pass: present, or copy to the readback buffer.
  virtual void addOutputPass(RenderGraph& graph, ImageHandle output) = 0;
  virtual SubmitSync submitSync() const = 0;
  // After the frame was submitted: presents (window) or nothing (headless).
  virtual void finishFrame() = 0;
};

}  // namespace engine
