// sky_scene's tuning panel in a window on a virtual display, driven by a
// scripted frame sequence (mouse input fed through ImGui's IO API, not a real
// mouse): pausing, stepping, an optics and a sun slider, and "save scene"
// reach the scene, the saved file loads back to what the panel shows, and
// validation (synchronization included) reports nothing throughout.
#include <gtest/gtest.h>

#include <imgui.h>

#include <filesystem>
#include <string>

#include "engine/gpu/context.h"
#include "samples/sky_scene/scene_loader.h"
#include "samples/sky_scene/sky_window.h"

namespace sky_scene {
namespace {

const std::filesystem::path kOut = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "tests" / "panel";

Options panelOptions() {
  Options options;
  options.scene.terrain = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "bin" / "terrain.glb";
  vkclouds::CloudDesc cloud = defaultCloud();
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 32;
  cloud.simulation.warmUpSteps = 30;
  options.scene.clouds = {cloud};
  options.scene.quality = vkclouds::qualityPreset(vkclouds::QualityPreset::Low);
  options.saveScene = kOut / "saved_scene.json";
  return options;
}

class PanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(kOut);
    std::filesystem::remove(kOut / "saved_scene.json");
    window_ = std::make_unique<engine::Window>("vkclouds panel test", 1000, 760);
    engine::GpuContextOptions options;
    options.validation = true;
    options.instanceExtensions = engine::Window::requiredInstanceExtensions();
    options.createSurface = [&](VkInstance instance) { return window_->createSurface(instance); };
    context_ = std::make_unique<engine::GpuContext>(options);
    sky_ = std::make_unique<SkyWindow>(*context_, *window_, panelOptions());
  }
  void TearDown() override {
    sky_.reset();
    if (context_) {
      EXPECT_EQ(context_->validationLog().messageCount(), 0u) << "validation reported messages";
    }
    context_.reset();
    window_.reset();
  }

  // One frame with the mouse at (x, y), the left button down or not.
  void frame(float x = -1.0f, float y = -1.0f, bool down = false) {
    window_->pollEvents();
    ASSERT_TRUE(sky_->frame(seconds_, 1.0 / 30.0, [&](ImGuiIO& io) {
      io.MousePos = x < 0 ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(x, y);
      io.MouseDown[0] = down;
    }));
    seconds_ += 1.0 / 30.0;
  }
  // Moves to the widget `fraction` of the way across its frame (a slider's track), presses and releases there.
  void click(const std::string& widget, float fraction = 0.5f) {
    const auto found = sky_->panel().widgets().find(widget);
    ASSERT_NE(found, sky_->panel().widgets().end()) << "the panel drew no widget '" << widget << "' in sight";
    const WidgetRect r = found->second;
    const float x = r.x0 + fraction * (r.frameX1 - r.x0), y = r.centerY();
    frame(x, y, false);
    frame(x, y, true);
    frame(x, y, false);
    frame();
  }
  const SceneSettings& scene() const { return sky_->editor().scene(); }
  uint64_t steps() const {
    vkclouds::CloudStatus status;
    EXPECT_TRUE(sky_->renderer().clouds().cloudStatus(sky_->renderer().cloudIds()[0], status).ok());
    return status.steps;
  }

  std::unique_ptr<engine::Window> window_;
  std::unique_ptr<engine::GpuContext> context_;
  std::unique_ptr<SkyWindow> sky_;
  double seconds_ = 0.0;
};

TEST_F(PanelTest, ScriptedClicksEditTheSceneAndSaveIt) {
  for (int i = 0; i < 3; ++i) frame();  // the panel lays itself out
  click("cloud/run");
  EXPECT_FALSE(scene().clouds[0].simulation.dynamics) << "the cloud is paused";
  const uint64_t paused = steps();
  for (int i = 0; i < 10; ++i) frame();
  EXPECT_EQ(steps(), paused) << "a paused cloud does not step";
  click("cloud/step");
  EXPECT_EQ(steps(), paused + 1);

  click("cloud/albedo", 0.25f);  // the slider's value follows the click: about a quarter of [0, 1]
  EXPECT_NEAR(scene().clouds[0].optics.albedo, 0.25, 0.06);
  EXPECT_EQ(steps(), paused + 1) << "new optics relight, they do not step";
  click("sun/elevation", 0.5f);  // [-10, 90]
  EXPECT_NEAR(scene().environment.sunElevationDegrees, 40.0f, 4.0f);

  click("save/save scene");
  EXPECT_NE(sky_->panel().status().find("saved"), std::string::npos) << sky_->panel().status();
  SceneSettings saved;
  applySceneFile(kOut / "saved_scene.json", saved);
  ASSERT_EQ(saved.clouds.size(), 1u);
  EXPECT_DOUBLE_EQ(saved.clouds[0].optics.albedo, scene().clouds[0].optics.albedo);
  EXPECT_FALSE(saved.clouds[0].simulation.dynamics);
  EXPECT_EQ(saved.clouds[0].simulation.warmUpSteps, paused + 1) << "it reopens at the steps it had run";
  EXPECT_FLOAT_EQ(saved.environment.sunElevationDegrees, scene().environment.sunElevationDegrees);

  sky_->captureOutputNextFrame(kOut / "window_with_panel.png");
  frame();
  EXPECT_TRUE(std::filesystem::exists(kOut / "window_with_panel.png"));
  sky_->screenshotNextFrame(kOut / "screenshot");
  frame();
  EXPECT_TRUE(std::filesystem::exists(kOut / "screenshot.png"));
  EXPECT_TRUE(std::filesystem::exists(kOut / "screenshot.npy"));
}

}  // namespace
}  // namespace sky_scene
