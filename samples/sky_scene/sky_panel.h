#pragma once
// sky_scene's tuning panel (Dear ImGui, window only): the sun or a time of
// day that moves it, the exposure and cloud shadows, each cloud's CA settings
// and optics with pause / step / reset / reseed, the quality preset and every
// knob, and "save scene"; beside it, the GPU time of every pass and the frame time.
// Each widget hands its change to the SceneEditor at once, which runs only
// the work the change needs. Draw it between ImGuiLayer::newFrame and addPass.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/gpu/gpu_timer.h"
#include "engine/scene/camera.h"
#include "samples/sky_scene/pass_history.h"
#include "samples/sky_scene/scene_editor.h"

namespace sky_scene {

// What the panel shows of the frame before.
struct PanelFrame {
  double seconds = 0.0;        // the scene's clock
  double frameSeconds = 0.0;   // wall time since the frame before
  engine::Camera camera;       // for "save scene"
  std::vector<engine::ScopeTime> passes;       // the engine's passes, GPU ms
  std::vector<engine::ScopeTime> cloudPasses;  // the clouds module's own, GPU ms (inside "clouds")
};

// A widget's place on screen in the last frame, in pixels: scripted tests click there.
struct WidgetRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the whole item, its label included
  float frameX1 = 0;                      // where its frame ends (a slider's track), before the label
  float centerX() const { return 0.5f * (x0 + x1); }
  float centerY() const { return 0.5f * (y0 + y1); }
};

class SkyPanel {
 public:
  SkyPanel(SceneEditor& editor, std::filesystem::path savePath);

  void draw(const PanelFrame& frame);

  // Every widget drawn in the last frame by its label ("cloud/run", "quality/max steps", "save scene", ...).
  const std::map<std::string, WidgetRect>& widgets() const { return widgets_; }
  // The last edit's error or the last save's confirmation.
  const std::string& status() const { return status_; }
  uint32_t selectedCloud() const { return cloud_; }

 private:
  void drawSun(double frameSeconds);
  void drawCloud(double seconds);
  void drawSimulation(double seconds);
  void drawOptics();
  void drawQuality();
  void drawTimings();
  void drawSave(const PanelFrame& frame);
  // Records the last widget's rectangle under `section/label`; returns `changed` for chaining.
  bool remember(const char* label, bool changed = false);
  // Runs an edit; an error the module or the editor reports is shown, not thrown.
  template <typename Edit>
  void apply(Edit&& edit);

  SceneEditor& editor_;
  std::string section_;
  std::map<std::string, WidgetRect> widgets_;
  std::string status_;
  bool statusIsError_ = false;
  uint32_t cloud_ = 0;
  bool timeOfDay_ = false, playing_ = false;
  float hour_ = 10.0f, hoursPerSecond_ = 0.5f;
  std::array<char, 512> savePath_{};
  std::vector<float> frameMs_;  // the last frames' wall times, oldest first
  PassHistory passes_, cloudPasses_;
};

}  // namespace sky_scene
