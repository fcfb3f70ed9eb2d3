#include "samples/sky_scene/sky_options.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>

#include "engine/platform/executable_path.h"
#include "engine/scene/input_error.h"
#include "engine/scene/scene_file.h"

namespace sky_scene {

ParseResult parseOptions(int argc, char** argv) {
  ParseResult result;
  Options& o = result.options;
  CLI::App app{"vkclouds sky scene: terrain under an analytic sky. Opens a window when a display is available, "
               "otherwise (or with --headless) renders offscreen and writes a PNG."};
  std::filesystem::path sceneFile, gltf;
  std::optional<std::vector<float>> cameraPosition;
  std::optional<float> yaw, pitch, fov, sunAzimuth, sunElevation;
  app.add_flag("--headless", o.headless, "render offscreen and write --out, even with a display");
  app.add_option("--width", o.width, "output width in pixels")->check(CLI::Range(16u, 8192u));
  app.add_option("--height", o.height, "output height in pixels")->check(CLI::Range(16u, 8192u));
  app.add_option("--frames", o.frames, "headless: render N frames and write the last; window: quit after N frames")
      ->check(CLI::Range(1u, 1000000u));
  app.add_option("--frame-seconds", o.frameSeconds, "simulated seconds per headless frame")->check(CLI::Range(0.0, 60.0));
  app.add_option("--out", o.out, "PNG written in headless mode");
  app.add_option("--gltf", gltf, "terrain glTF (.gltf or .glb); default: the generated terrain.glb")
      ->check(CLI::ExistingFile);
  app.add_option("--scene", sceneFile, "scene file (JSON): camera, sun, sky, terrain")->check(CLI::ExistingFile);
  app.add_option("--device", o.device, "use the Vulkan device whose name contains this text (also $VKCLOUDS_DEVICE)");
  app.add_flag("--validation", o.validation, "enable Vulkan validation and synchronization validation");
  app.add_option("--camera-position", cameraPosition, "camera position x,y,z in metres")->delimiter(',')->expected(3);
  app.add_option("--yaw", yaw, "camera yaw in degrees")->check(CLI::Range(-360.0f, 360.0f));
  app.add_option("--pitch", pitch, "camera pitch in degrees")->check(CLI::Range(-89.0f, 89.0f));
  app.add_option("--fov", fov, "vertical field of view in degrees")->check(CLI::Range(1.0f, 170.0f));
  app.add_option("--sun-azimuth", sunAzimuth, "sun azimuth in degrees")->check(CLI::Range(-360.0f, 360.0f));
  app.add_option("--sun-elevation", sunElevation, "sun elevation in degrees")->check(CLI::Range(-90.0f, 90.0f));
  app.add_option("--exposure", o.scene.tonemap.exposure, "tonemap exposure")->check(CLI::Range(0.001f, 1000.0f));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    result.exitCode = app.exit(e);
    return result;
  } catch (const CLI::ParseError& e) {
    std::cerr << "sky_scene: " << e.what() << "\nRun with --help for the options.\n";
    result.exitCode = 2;
    return result;
  }

  try {
    o.scene.terrain = engine::executableDirectory() / "terrain.glb";
    if (!sceneFile.empty()) {
      const engine::SceneFile scene = engine::loadSceneFile(sceneFile, {"clouds"});
      o.scene.camera = scene.camera;
      o.scene.environment = scene.environment;
      if (scene.terrain) o.scene.terrain = *scene.terrain;
    }
    if (!gltf.empty()) o.scene.terrain = gltf;
    if (!std::filesystem::exists(o.scene.terrain))
      throw engine::InputError("terrain '" + o.scene.terrain.string() + "' does not exist (pass --gltf FILE)");
    if (cameraPosition) {
      for (float c : *cameraPosition)
        if (!std::isfinite(c) || std::abs(c) > 1e7f) throw engine::InputError("--camera-position: components must be finite and within 1e7 m");
      o.scene.camera.position = {(*cameraPosition)[0], (*cameraPosition)[1], (*cameraPosition)[2]};
    }
    if (yaw) o.scene.camera.yawDegrees = *yaw;
    if (pitch) o.scene.camera.pitchDegrees = *pitch;
    if (fov) o.scene.camera.fovYDegrees = *fov;
    if (sunAzimuth) o.scene.environment.sunAzimuthDegrees = *sunAzimuth;
    if (sunElevation) o.scene.environment.sunElevationDegrees = *sunElevation;
  } catch (const engine::InputError& e) {
    std::cerr << "sky_scene: " << e.what() << "\n";
    result.exitCode = 2;
  }
  return result;
}

}  // namespace sky_scene
