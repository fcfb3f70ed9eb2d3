// The windowed target under a (virtual) X display: frames present, resizing
// rebuilds the swapchain, an iconified window draws nothing and does not fail.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <cstdio>
#include <filesystem>

#include "engine/gpu/context.h"
#include "engine/platform/window.h"
#include "engine/platform/window_target.h"
#include "samples/sky_scene/sky_renderer.h"

namespace engine {
namespace {

TEST(WindowTarget, PresentsResizesAndSurvivesIconify) {
  Window window("vkclouds window test", 320, 200);
  GpuContextOptions options;
  options.validation = true;
  options.instanceExtensions = Window::requiredInstanceExtensions();
  options.createSurface = [&](VkInstance instance) { return window.createSurface(instance); };
  GpuContext context(options);
  WindowTarget target(context, window);
  sky_scene::SceneSettings settings;
  settings.terrain = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "bin" / "terrain.glb";
  sky_scene::SkyRenderer renderer(context, settings, target.format());
  FrameRecorder recorder(context);

  auto drawSome = [&](int frames) {
    int drawn = 0;
    for (int i = 0; i < frames; ++i) {
      window.pollEvents();
      drawn += renderer.drawFrame(recorder, target, settings.camera, i / 60.0) ? 1 : 0;
    }
    return drawn;
  };
  EXPECT_EQ(drawSome(3), 3);
  EXPECT_EQ(target.extent().width, 320u);

  glfwSetWindowSize(window.handle(), 400, 260);
  for (int i = 0; i < 50 && window.framebufferSize().width != 400; ++i) window.waitEvents();
  ASSERT_EQ(window.framebufferSize().width, 400u) << "the X server did not resize the window";
  EXPECT_GE(drawSome(3), 2);  // a frame may be skipped while the swapchain is rebuilt
  EXPECT_EQ(target.extent().width, 400u);
  EXPECT_EQ(target.extent().height, 260u);
  EXPECT_GE(target.recreations(), 1u);

  glfwIconifyWindow(window.handle());
  window.waitEvents();
  const bool zeroSized = window.framebufferSize().width == 0;
  const int drawnIconified = drawSome(2);
  if (zeroSized) {
    EXPECT_EQ(drawnIconified, 0);
  } else {
    std::printf("note: the X server kept the iconified window's size (no window manager): minimise not exercised\n");
  }
  glfwRestoreWindow(window.handle());
  window.waitEvents();
  EXPECT_GE(drawSome(3), 2);
  recorder.finish();

  std::string messages;
  for (const std::string& m : context.validationLog().messages()) messages += m + "\n";
  EXPECT_EQ(context.validationLog().messageCount(), 0u) << messages;
}

}  // namespace
}  // namespace engine
