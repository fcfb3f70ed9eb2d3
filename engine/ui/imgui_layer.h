#pragma once
// Dear ImGui in a window (Debian's libimgui-dev with its GLFW and Vulkan
// backends): one ImGui context, input from the window, and a render-graph
// pass that draws the frame's widgets over the output image (after the
// tonemap, before present). A window-only layer: the engine core and the
// headless path never link it.
//
//   ImGuiLayer ui(context, window, target.format());
//   ui.newFrame();  ImGui::Begin(...); ... ImGui::End();
//   output = ui.addPass(graph, output);
//
// The 1.86 Vulkan backend draws inside a VkRenderPass (it predates dynamic
// rendering): the pass begins one of its own over the output, which the
// graph hands it in the colour-attachment layout (Access::ColorAttachmentByPass).
#include <vulkan/vulkan.h>

#include <deque>
#include <functional>

#include "engine/gpu/device_handle.h"
#include "engine/graph/render_graph.h"

struct ImGuiContext;
struct ImGuiIO;

namespace engine {

class GpuContext;
class Window;

class ImGuiLayer {
 public:
  // `framesInFlight`: frames the host records before it waits for the oldest (FrameRecorder: 1), which is how
  // long a frame's framebuffer must outlive its recording.
  ImGuiLayer(GpuContext& context, Window& window, VkFormat outputFormat, uint32_t framesInFlight = 1);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Starts the frame's widgets (ending the last frame's, if it was never drawn: a minimised window). `feed`, if
  // given, runs after the window's input is read and before ImGui sees it: scripted input (tests) through the
  // ImGuiIO API.
  void newFrame(const std::function<void(ImGuiIO&)>& feed = {});
  // Ends the frame's widgets and draws them over `output` (in the graph's output format).
  [[nodiscard]] ImageHandle addPass(RenderGraph& graph, ImageHandle output);

  // The widgets took the mouse or the keyboard this frame: the host's own controls should leave it alone.
  bool capturesMouse() const;
  bool capturesKeyboard() const;

 private:
  void record(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent);

  GpuContext& context_;
  ImGuiContext* imgui_ = nullptr;
  DeviceHandle<VkDescriptorPool> descriptors_;
  DeviceHandle<VkRenderPass> renderPass_;
  uint32_t framesInFlight_;
  std::deque<DeviceHandle<VkFramebuffer>> framebuffers_;  // the newest last; older ones retire as frames finish
  bool backendsReady_ = false;
  bool frameOpen_ = false;  // newFrame() was called and addPass() not yet
};

}  // namespace engine
