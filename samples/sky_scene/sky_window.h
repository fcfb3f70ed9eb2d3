#pragma once
// sky_scene in a window: the fly camera, the tuning panel (Dear ImGui, drawn
// after the tonemap), F12 screenshots of the view, Esc to quit. SkyWindow is
// one frame of it, so that tests can drive it with scripted panel input.
#include <filesystem>
#include <functional>
#include <memory>

#include "engine/platform/fly_camera.h"
#include "engine/platform/window.h"
#include "engine/platform/window_target.h"
#include "engine/ui/imgui_layer.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_panel.h"

namespace sky_scene {

class SkyWindow {
 public:
  SkyWindow(engine::GpuContext& context, engine::Window& window, const Options& options);

  // One frame at `seconds` on the scene's clock, `frameSeconds` after the last. `feed` gives the panel scripted
  // input (ImGui's IO API), after the window's. Returns false when nothing could be drawn (minimised).
  bool frame(double seconds, double frameSeconds, const std::function<void(ImGuiIO&)>& feed = {});
  // The next frame also writes `<stem>.png` (the view, without the panel) and `<stem>.npy` (linear HDR).
  void screenshotNextFrame(std::filesystem::path stem) { screenshot_ = std::move(stem); }
  // The next frame's whole output, the panel included, is written to `file` (README pictures, tests).
  void captureOutputNextFrame(std::filesystem::path file) { outputCapture_ = std::move(file); }

  const SkyPanel& panel() const { return panel_; }
  const SceneEditor& editor() const { return editor_; }
  engine::FrameRecorder& recorder() { return recorder_; }
  const SkyRenderer& renderer() const { return renderer_; }

 private:
  void handleKeys();

  engine::Window& window_;
  engine::WindowTarget target_;
  SkyRenderer renderer_;
  engine::FrameRecorder recorder_;
  SceneEditor editor_;
  SkyPanel panel_;
  std::unique_ptr<engine::ImGuiLayer> ui_;  // none with --no-panel
  engine::FlyCamera fly_;
  engine::Camera camera_;
  std::filesystem::path screenshot_, outputCapture_;
  bool f12WasDown_ = false, tabWasDown_ = false;
  bool panelShown_ = true;
  uint32_t screenshots_ = 0;
};

// Opens the window and runs until it is closed (or for --frames frames); prints the per-pass GPU times at exit.
// Returns 0, or 1 when validation reported anything.
int runWindowed(const Options& options);

}  // namespace sky_scene
