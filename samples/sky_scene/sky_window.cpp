#include "samples/sky_scene/sky_window.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <iostream>

#include "engine/gpu/context.h"
#include "engine/platform/png.h"
#include "samples/sky_scene/sky_report.h"

namespace sky_scene {

SkyWindow::SkyWindow(engine::GpuContext& context, engine::Window& window, const Options& options)
    : window_(window),
      target_(context, window),
      renderer_(context, options.scene, target_.format(), SkyRenderer::WarmUpProgress::OnTerminal),
      recorder_(context),
      editor_(renderer_),
      panel_(editor_, options.saveScene),
      camera_(options.scene.camera) {
  if (options.panel) ui_ = std::make_unique<engine::ImGuiLayer>(context, window, target_.format());
}

void SkyWindow::handleKeys() {
  const bool typing = ui_ && panelShown_ && ui_->capturesKeyboard();
  if (window_.keyDown(GLFW_KEY_ESCAPE) && !typing) window_.requestClose();
  const bool f12 = window_.keyDown(GLFW_KEY_F12), tab = window_.keyDown(GLFW_KEY_TAB);
  if (f12 && !f12WasDown_) screenshot_ = "sky_screenshot_" + std::to_string(++screenshots_);
  if (tab && !tabWasDown_ && !typing) panelShown_ = !panelShown_;
  f12WasDown_ = f12;
  tabWasDown_ = tab;
}

bool SkyWindow::frame(double seconds, double frameSeconds, const std::function<void(ImGuiIO&)>& feed) {
  handleKeys();
  const bool panel = ui_ && panelShown_;
  // The panel's widgets keep the mouse and keys they are using from the camera.
  if (!panel || !(ui_->capturesMouse() || ui_->capturesKeyboard()))
    fly_.update(window_, camera_, static_cast<float>(frameSeconds));
  Overlay overlay;
  if (panel) {
    PanelFrame shown{seconds, frameSeconds, camera_, recorder_.lastTimings(), {}};
    for (const vkclouds::PassTime& pass : renderer_.clouds().lastFrameTimes())
      shown.cloudPasses.push_back({pass.name, pass.milliseconds});
    ui_->newFrame(feed);
    panel_.draw(shown);
    overlay = [this](engine::RenderGraph& graph, engine::ImageHandle output) { return ui_->addPass(graph, output); };
  }
  FrameCapture capture;
  capture.hdr = !screenshot_.empty();
  capture.ldr = !screenshot_.empty() ? FrameCapture::Ldr::View
                : !outputCapture_.empty() ? FrameCapture::Ldr::Output : FrameCapture::Ldr::None;
  const bool capturing = capture.hdr || capture.ldr != FrameCapture::Ldr::None;
  if (!renderer_.drawFrame(recorder_, target_, camera_, seconds, capturing ? &capture : nullptr, overlay)) return false;
  if (!screenshot_.empty()) {
    engine::writePng(screenshot_.string() + ".png", capture.ldrImage);
    writeRaw(screenshot_.string() + ".npy", {capture.ldrImage.width, capture.ldrImage.height}, capture.hdrPixels);
    std::cout << "wrote " << screenshot_.string() << ".png (the view)\n";
    screenshot_.clear();
  } else if (!outputCapture_.empty()) {
    engine::writePng(outputCapture_, capture.ldrImage);
    std::cout << "wrote " << outputCapture_.string() << " (the window)\n";
    outputCapture_.clear();
  }
  return true;
}

int runWindowed(const Options& options) {
  engine::Window window("vkclouds sky scene", options.width, options.height);
  engine::GpuContextOptions contextOpts = contextOptions(options);
  contextOpts.instanceExtensions = engine::Window::requiredInstanceExtensions();
  contextOpts.createSurface = [&](VkInstance instance) { return window.createSurface(instance); };
  engine::GpuContext context(contextOpts);
  printDevice(context);
  printClouds(options.scene);
  SkyWindow sky(context, window, options);
  std::cout << "window: drag with the left mouse button to look, WASD/QE to move, Shift to hurry, Tab shows or hides "
               "the panel, F12 writes a screenshot, Esc quits\n";

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  uint64_t frames = 0;
  while (!window.shouldClose() && (options.frames == 0 || frames < options.frames)) {
    window.pollEvents();
    const auto now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - start).count();
    if (!options.windowCapture.empty() && frames + 1 == options.frames) sky.captureOutputNextFrame(options.windowCapture);
    if (sky.frame(seconds, std::chrono::duration<double>(now - last).count()))
      ++frames;
    else
      window.waitEvents();  // minimised or swapchain rebuilt: nothing to draw now
    last = now;
  }
  sky.recorder().finish();
  return printSummary(context, sky.recorder(), sky.renderer());
}

}  // namespace sky_scene
