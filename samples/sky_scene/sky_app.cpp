#include "samples/sky_scene/sky_app.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstring>
#include <cstdlib>
#include <iostream>

#include "engine/gpu/context.h"
#include "engine/gpu/device_selection.h"
#include "engine/platform/fly_camera.h"
#include "engine/core/input_error.h"
#include "engine/platform/headless_target.h"
#include "engine/platform/window.h"
#include "engine/platform/window_target.h"
#include "engine/scene/npy.h"
#include "samples/sky_scene/clouds_adapter.h"

namespace sky_scene {
namespace {

// A display variable that is set but empty (DISPLAY= scripts/sky.sh) names no display.
bool displayAvailable() {
  auto named = [](const char* variable) {
    const char* value = std::getenv(variable);
    return value != nullptr && *value != '\0';
  };
  return named("DISPLAY") || named("WAYLAND_DISPLAY");
}

engine::GpuContextOptions contextOptions(const Options& options) {
  engine::GpuContextOptions context;
  context.validation = options.validation || engine::validationRequestedByEnvironment();
  context.deviceName = options.device;
  return context;
}

void printDevice(const engine::GpuContext& context) {
  const auto& properties = context.properties();
  std::cout << "device: " << properties.deviceName << " (" << engine::deviceTypeName(properties.deviceType) << ")"
            << (context.validationEnabled() ? ", validation on" : "") << "\n";
}

void printClouds(const SceneSettings& scene) {
  std::cout << "clouds: " << scene.clouds.size();
  static constexpr const char* kRules[] = {"dobashi", "dobashi_wind", "fan2014"};
  if (scene.clouds.size() > 8) {  // a field: the ranges, not a line per cloud
    uint32_t fewest = UINT32_MAX, most = 0, simulated = 0;
    for (const vkclouds::CloudDesc& cloud : scene.clouds) {
      if (cloud.isStatic) continue;
      ++simulated;
      const vkclouds::Simulation& sim = cloud.simulation;
      fewest = std::min({fewest, sim.gridX, sim.gridY, sim.gridZ});
      most = std::max({most, sim.gridX, sim.gridY, sim.gridZ});
    }
    std::cout << " (" << simulated << " simulated";
    if (simulated > 0) std::cout << ", " << fewest << " to " << most << " cells a side";
    std::cout << ")\ncloud quality: " << vkclouds::describe(scene.quality) << "\n";
    return;
  }
  for (const vkclouds::CloudDesc& cloud : scene.clouds) {
    const vkclouds::Simulation& sim = cloud.simulation;
    if (cloud.isStatic) {
      const vkclouds::StaticDensity& d = cloud.staticDensity;
      std::cout << "  [static " << d.gridX << "x" << d.gridY << "x" << d.gridZ << "]";
      continue;
    }
    std::cout << "  [" << sim.gridX << "x" << sim.gridY << "x" << sim.gridZ << " " << kRules[static_cast<int>(sim.rule)]
              << ", " << sim.stepsPerSecond << " steps/s, warm-up " << sim.warmUpSteps << (sim.wind ? ", wind" : "") << "]";
  }
  std::cout << "\ncloud quality: " << vkclouds::describe(scene.quality) << "\n";
}

void writeRaw(const std::filesystem::path& file, VkExtent2D extent, const std::vector<float>& pixels) {
  engine::writeNpyFloats(file, {extent.height, extent.width, 4}, pixels);
  std::cout << "wrote " << file.string() << " (linear HDR, float32 " << extent.height << "x" << extent.width << "x4)\n";
}

// What the module culled, ran and deferred in the last frame, and the clouds' levels of detail.
void printCloudWork(const SkyRenderer& renderer) {
  const vkclouds::FrameStats s = renderer.clouds().lastFrameStats();
  if (s.clouds == 0) return;
  double finest = 0.0, coarsest = 1.0;
  for (const vkclouds::CloudId id : renderer.cloudIds()) {
    vkclouds::CloudStatus status;
    throwOnError(renderer.clouds().cloudStatus(id, status));
    if (status.culled) continue;
    finest = std::max(finest, status.levelOfDetail);
    coarsest = std::min(coarsest, status.levelOfDetail);
  }
  std::cout << "last frame: " << s.clouds << " clouds, " << s.culled << " culled, " << s.caSteps << " CA steps, "
            << s.lightUpdates << " light updates, " << s.deferred << " with work deferred (estimated "
            << s.estimatedUpdateMs << " ms)";
  if (s.culled < s.clouds) std::cout << ", level of detail " << coarsest << " to " << finest;
  std::cout << "\n";
}

void printSummary(engine::GpuContext& context, const engine::FrameRecorder& recorder, const SkyRenderer& renderer) {
  std::cout << "GPU time per pass over " << recorder.framesSubmitted() << " frame(s):\n" << recorder.stats().table();
  const std::string cloudTable = renderer.cloudStats().table();
  if (cloudTable.find('\n') + 1 < cloudTable.size())  // more than the header
    std::cout << "of which the clouds module's passes (the frames before the last):\n" << cloudTable;
  printCloudWork(renderer);
  if (context.validationEnabled())
    std::cout << "validation: " << context.validationLog().errorCount() << " error(s), "
              << context.validationLog().warningCount() << " warning(s)\n";
}

int runHeadless(const Options& options) {
  engine::GpuContext context(contextOptions(options));
  printDevice(context);
  printClouds(options.scene);
  engine::HeadlessTarget target(context, {options.width, options.height});
  SkyRenderer renderer(context, options.scene, target.format());
  engine::FrameRecorder recorder(context);
  const uint32_t frames = options.frames ? options.frames : 1;
  if (!options.timeLapse.empty()) std::filesystem::create_directories(options.timeLapse);
  FrameCapture capture;
  for (uint32_t frame = 0; frame < frames; ++frame) {
    const bool last = frame + 1 == frames;
    capture.hdr = last && !options.outRaw.empty();
    renderer.drawFrame(recorder, target, options.scene.camera, frame * options.frameSeconds, &capture);
    if (!options.timeLapse.empty()) {
      recorder.finish();
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05u.png", frame);
      engine::writePng(options.timeLapse / name, target.pixels());
    }
  }
  recorder.finish();
  engine::writePng(options.out, target.pixels());
  if (!options.timeLapse.empty()) std::cout << "wrote " << frames << " frames to " << options.timeLapse.string() << "\n";
  if (!options.outRaw.empty()) writeRaw(options.outRaw, target.extent(), capture.hdrPixels);
  if (!options.dumpLight.empty()) {
    if (renderer.cloudIds().empty()) throw engine::InputError("--dump-light: the scene has no cloud");
    std::vector<float> light;
    uint32_t size[3];
    throwOnError(renderer.clouds().readLightVolume(renderer.cloudIds().front(), light, size));
    engine::writeNpyFloats(options.dumpLight, {size[2], size[1], size[0]}, light);
    std::cout << "wrote " << options.dumpLight.string() << " (light volume " << size[0] << "x" << size[1] << "x" << size[2]
              << ")\n";
  }
  std::cout << "wrote " << options.out.string() << " (" << options.width << "x" << options.height << ", frame " << frames
            << ")\n";
  printSummary(context, recorder, renderer);
  return context.validationLog().messageCount() == 0 ? 0 : 1;
}

int runWindowed(const Options& options) {
  engine::Window window("vkclouds sky scene", options.width, options.height);
  engine::GpuContextOptions contextOpts = contextOptions(options);
  contextOpts.instanceExtensions = engine::Window::requiredInstanceExtensions();
  contextOpts.createSurface = [&](VkInstance instance) { return window.createSurface(instance); };
  engine::GpuContext context(contextOpts);
  printDevice(context);
  printClouds(options.scene);
  engine::WindowTarget target(context, window);
  SkyRenderer renderer(context, options.scene, target.format());
  engine::FrameRecorder recorder(context);
  engine::FlyCamera fly;
  engine::Camera camera = options.scene.camera;
  std::cout << "window: drag with the left mouse button to look, WASD/QE to move, Shift to hurry, Esc to quit\n";

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  while (!window.shouldClose() && (options.frames == 0 || renderer.framesDrawn() < options.frames)) {
    window.pollEvents();
    if (window.keyDown(GLFW_KEY_ESCAPE)) window.requestClose();
    const auto now = Clock::now();
    fly.update(window, camera, std::chrono::duration<float>(now - last).count());
    last = now;
    if (!renderer.drawFrame(recorder, target, camera, std::chrono::duration<double>(now - start).count()))
      window.waitEvents();  // minimised or swapchain rebuilt: nothing to draw now
  }
  recorder.finish();
  printSummary(context, recorder, renderer);
  return context.validationLog().messageCount() == 0 ? 0 : 1;
}

}  // namespace

int run(const Options& options) {
  if (!options.headless && displayAvailable()) return runWindowed(options);
  if (!options.headless) std::cout << "no display found ($DISPLAY unset or empty): rendering headless to " << options.out.string() << "\n";
  return runHeadless(options);
}

}  // namespace sky_scene
