#include "samples/sky_scene/sky_app.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "engine/core/input_error.h"
#include "engine/gpu/context.h"
#include "engine/platform/headless_target.h"
#include "engine/scene/npy.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "samples/sky_scene/frame_times.h"
#include "samples/sky_scene/reference_dump.h"
#include "samples/sky_scene/sky_report.h"

namespace sky_scene {

// A display variable that is set but empty (DISPLAY= scripts/sky.sh) names no display.
bool displayAvailable() {
  auto named = [](const char* variable) {
    const char* value = std::getenv(variable);
    return value != nullptr && *value != '\0';
  };
  return named("DISPLAY") || named("WAYLAND_DISPLAY");
}

int runHeadless(const Options& options) {
  engine::GpuContext context(contextOptions(options));
  printDevice(context);
  printClouds(options.scene);
  engine::HeadlessTarget target(context, {options.width, options.height});
  SkyRenderer renderer(context, options.scene, target.format(), SkyRenderer::WarmUpProgress::OnTerminal);
  engine::FrameRecorder recorder(context);
  const uint32_t frames = options.frames ? options.frames : 1;
  if (std::error_code error; !options.timeLapse.empty() && !std::filesystem::create_directories(options.timeLapse, error) && error)
    throw engine::InputError("--time-lapse '" + options.timeLapse.string() + "': cannot make the folder (" + error.message() + ")");
  FrameCapture capture;
  FrameTimesLog frameTimes;
  // The host's timings are of the last frame waited for; the module's, read as it records a frame, of the one before.
  auto logTimes = [&](uint32_t drawn) {
    if (!recorder.lastTimings().empty()) frameTimes.addHost(recorder.lastTimingsFrame(), recorder.lastTimings());
    if (drawn > 0) frameTimes.addClouds(drawn - 1, renderer.lastCloudTimes());
  };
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
    logTimes(frame);
  }
  recorder.finish();
  if (!options.frameTimes.empty()) {
    logTimes(0);
    frameTimes.write(options.frameTimes);
    std::cout << "wrote " << options.frameTimes.string() << " (GPU ms per pass, " << frameTimes.frames() << " frames)\n";
  }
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
  if (!options.dumpClouds.empty()) {
    writeReferenceDump(options.dumpClouds, renderer, options.scene.camera, target.extent());
    std::cout << "wrote " << renderer.cloudIds().size() << " cloud(s) and reference.json to " << options.dumpClouds.string() << "\n";
  }
  std::cout << "wrote " << options.out.string() << " (" << options.width << "x" << options.height << ", frame " << frames
            << ")\n";
  return printSummary(context, recorder, renderer);
}

}  // namespace sky_scene
