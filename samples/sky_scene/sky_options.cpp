#include "samples/sky_scene/sky_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "engine/cli/checks.h"
#include "engine/platform/executable_path.h"
#include "engine/platform/file_output.h"
#include "engine/core/input_error.h"
#include "engine/platform/file_input.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "samples/sky_scene/reference_dump.h"
#include "samples/sky_scene/scene_loader.h"
#include "vkclouds/cloud_json.h"

namespace sky_scene {

vkclouds::CloudDesc defaultCloud() {
  vkclouds::CloudDesc cloud;
  // Forms from a few seeds over a few seconds, then lives on, drifting across
  // the view; the CA's own wind shears it a little, faster aloft. The scene
  // opens on it formed (--warm-up 0 shows it forming).
  vkclouds::Simulation& s = cloud.simulation;
  s.dobashiInitialState = true;
  s.initialHumidity = 0.6;
  s.initialActivation = 0.0005;
  s.warmUpSteps = 60;
  s.wind = true;
  s.windBottom = 0.0;
  s.windTop = 0.03;
  cloud.placement.center = {-400.0f, 1250.0f, -800.0f};
  cloud.placement.velocity = {12.0f, 0.0f, 0.0f};
  return cloud;
}

namespace {

// An output folder (made later, with what goes in it): a folder already, or a new name its parent takes.
void checkOutputFolder(const std::filesystem::path& folder, const std::string& flag) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(folder, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
    throw engine::InputError(flag + " '" + folder.string() + "': is a file, not a folder");
  engine::checkOutputPath(std::filesystem::is_directory(status) ? folder / "a_file" : folder, flag);
}

struct CloudFlags {
  std::optional<std::string> quality, lightSweep;
  std::optional<double> samplesPerVoxel, lightScale, lightInterval, renderScale, cutoff, maxDistance, updateBudget, shadowDistance,
      lodPixels, lodMinimum, tinyPixels, lightCellDepth, fullResolutionPixels;
  std::optional<unsigned> maxSteps, densityRadius, warmUp, catchUp, shadowMapSize, temporal, lightFrames, orders;
  bool noJitter = false, noClouds = false, noShadows = false, noInterCloudShadows = false;
  std::vector<std::filesystem::path> cloudFiles;
  std::filesystem::path density;
};

void addCloudFlags(CLI::App& app, CloudFlags& f, Options& o) {
  app.add_option("--quality", f.quality, "cloud quality preset")->check(CLI::IsMember({"low", "medium", "high", "ultra"}));
  app.add_option("--samples-per-voxel", f.samplesPerVoxel, "raymarch samples per voxel")->check(engine::cli::FiniteRange(0.01, 64.0));
  app.add_option("--max-steps", f.maxSteps, "raymarch steps per pixel at most")->check(CLI::Range(1u, 4096u));
  app.add_option("--light-scale", f.lightScale, "light-volume resolution: 1, 0.5 or 0.25 of the density grid")
      ->check(CLI::IsMember({"1", "0.5", "0.25"}));
  app.add_option("--light-interval", f.lightInterval, "seconds between light updates while the density changes (0: every frame)")
      ->check(engine::cli::FiniteRange(0.0, 3600.0));
  app.add_option("--density-radius", f.densityRadius, "density smoothing radius in cells")->check(CLI::Range(0u, 4u));
  app.add_option("--render-scale", f.renderScale, "cloud render scale: 1 or 0.5 (edge-aware upsample)")
      ->check(CLI::IsMember({"1", "0.5"}));
  app.add_option("--full-resolution-pixels", f.fullResolutionPixels,
                 "at render scale 0.5, clouds whose screen rectangle holds at most this many pixels are marched at full resolution (0: off)")
      ->check(engine::cli::FiniteRange(0.0, 1e8));
  app.add_option("--transmittance-cutoff", f.cutoff, "stop a ray when less than this shows through")->check(engine::cli::FiniteRange(0.0, 1.0));
  app.add_flag("--no-jitter", f.noJitter, "no jittered ray start (bands instead of noise)");
  app.add_option("--light-frames", f.lightFrames,
                 "frames a light update is spread over once a cloud is lit (1: all at once; 0: as the update budget needs, at least 3 for half of it)")
      ->check(CLI::Range(0u, 16u));
  app.add_option("--light-sweep", f.lightSweep, "how a light update sweeps: rays, or per-slice (the paper's baseline, slower)")
      ->check(CLI::IsMember({"rays", "per-slice"}));
  app.add_option("--scattering-orders", f.orders,
                 "the orders model's iterations of its scattering orders a light update takes on from the last")
      ->check(CLI::Range(1u, 16u));
  app.add_option("--temporal", f.temporal, "march 1 of every N cloud pixels a frame and reproject the rest: 1 (off), 4 or 16")
      ->check(CLI::IsMember({1u, 4u, 16u}));
  app.add_option("--lod-pixels-per-cell", f.lodPixels, "clouds whose cells cover fewer pixels march and relight less (0: off)")
      ->check(engine::cli::FiniteRange(0.0, 64.0));
  app.add_option("--lod-minimum", f.lodMinimum, "the least share of march samples a small cloud keeps")->check(engine::cli::FiniteRange(0.01, 1.0));
  app.add_option("--tiny-cloud-pixels", f.tinyPixels, "clouds at most this many pixels across are marched together (0: off)")
      ->check(engine::cli::FiniteRange(0.0, 256.0));
  app.add_option("--light-cell-depth", f.lightCellDepth,
                 "a large grid's light is coarsened below --light-scale while a light cell spans at most this many "
                 "optical depths (0: off)")
      ->check(engine::cli::FiniteRange(0.0, 100.0));
  app.add_flag("--no-cloud-shadows", f.noShadows, "the clouds cast no shadow on the terrain");
  app.add_flag("--no-inter-cloud-shadows", f.noInterCloudShadows, "a cloud's light ignores the clouds between it and the sun");
  app.add_option("--shadow-map-size", f.shadowMapSize, "cloud shadow map texels a side")->check(CLI::Range(16u, 8192u));
  app.add_option("--shadow-distance", f.shadowDistance, "metres the cloud shadow map covers a side")->check(engine::cli::FiniteRange(100.0, 1e6));
  app.add_option("--max-distance", f.maxDistance, "metres: farther clouds are not drawn, lit or stepped")
      ->check(engine::cli::FiniteRange(1.0, 1e7));
  app.add_option("--update-budget", f.updateBudget, "estimated GPU ms a frame for CA steps and light updates (0: no limit)")
      ->check(engine::cli::FiniteRange(0.0, 1000.0));
  app.add_option("--catch-up-steps", f.catchUp, "missed CA steps a cloud runs at most when back in view")
      ->check(CLI::Range(1u, 10000u));
  app.add_option("--cloud", f.cloudFiles, "a cloud description (JSON); repeat for more clouds")->check(engine::cli::RegularFile());
  app.add_option("--density", f.density, "render this static density (.npy float32 (Z, Y, X)) instead of the CA")
      ->check(engine::cli::RegularFile());
  app.add_flag("--no-clouds", f.noClouds, "no clouds");
  app.add_option("--warm-up", f.warmUp, "CA steps every cloud runs before the first frame (default: the cloud's own)")
      ->check(CLI::Range(0u, 100000u));
  app.add_option("--out-raw", o.outRaw, "headless: also write the linear HDR image (.npy float32 (H, W, 4))");
  app.add_option("--dump-light", o.dumpLight, "headless: write the first cloud's light volume (.npy float32 (Z, Y, X))");
  app.add_option("--time-lapse", o.timeLapse, "headless: write every frame as DIR/frame_NNNNN.png");
  app.add_option("--frame-times", o.frameTimes,
                 "headless: write each frame's GPU ms per pass (the host's and the clouds module's) as CSV, every frame "
                 "but the last");
  app.add_option("--dump-clouds", o.dumpClouds,
                 "headless: write each cloud's density as the last frame marched it, its box and optics, the camera "
                 "and the sun into DIR, for tools/reference/");
}

// Where the run will write can take the files, before any rendering (a time-lapse folder is made if missing).
void checkOutputs(const Options& o) {
  engine::checkDistinctFiles({{"--out", o.headless ? o.out : std::filesystem::path()},
                              {"--out-raw", o.outRaw},
                              {"--dump-light", o.dumpLight},
                              {"--frame-times", o.frameTimes},
                              {"--window-capture", o.windowCapture},
                              {"the terrain", o.scene.terrain}});
  if (o.headless) engine::checkOutputPath(o.out, "--out");
  if (!o.outRaw.empty()) engine::checkOutputPath(o.outRaw, "--out-raw");
  if (!o.dumpLight.empty()) engine::checkOutputPath(o.dumpLight, "--dump-light");
  if (!o.frameTimes.empty()) engine::checkOutputPath(o.frameTimes, "--frame-times");
  if (!o.windowCapture.empty()) {
    engine::checkOutputPath(o.windowCapture, "--window-capture");
    if (o.frames == 0) throw engine::InputError("--window-capture writes the last frame: give --frames N");
  }
  if (!o.timeLapse.empty()) checkOutputFolder(o.timeLapse, "--time-lapse");
  if (!o.dumpClouds.empty()) {
    checkOutputFolder(o.dumpClouds, "--dump-clouds");
    checkReferenceDumpable(o.scene);  // before the frames are drawn
  }
}

// Flags override the scene file, which overrides the defaults.
void applyCloudFlags(const CloudFlags& f, SceneSettings& scene) {
  if (f.quality) {
    const std::string presets[] = {"low", "medium", "high", "ultra"};
    const auto index = std::find(std::begin(presets), std::end(presets), *f.quality) - std::begin(presets);
    scene.quality = vkclouds::qualityPreset(static_cast<vkclouds::QualityPreset>(index));
  }
  vkclouds::Quality& q = scene.quality;
  if (f.samplesPerVoxel) q.samplesPerVoxel = *f.samplesPerVoxel;
  if (f.maxSteps) q.maxSteps = *f.maxSteps;
  if (f.lightScale) q.lightScale = *f.lightScale;
  if (f.lightInterval) q.lightUpdateInterval = *f.lightInterval;
  if (f.densityRadius) q.densityRadius = *f.densityRadius;
  if (f.renderScale) q.renderScale = *f.renderScale;
  if (f.fullResolutionPixels) q.fullResolutionPixels = *f.fullResolutionPixels;
  if (f.cutoff) q.transmittanceCutoff = *f.cutoff;
  if (f.noJitter) q.jitter = false;
  if (f.temporal) q.temporal = *f.temporal;
  if (f.lightFrames) q.lightUpdateFrames = *f.lightFrames;
  if (f.orders) q.scatteringOrders = *f.orders;
  if (f.lightSweep) q.lightSweep = *f.lightSweep == "per-slice" ? vkclouds::LightSweep::PerSlice : vkclouds::LightSweep::Rays;
  if (f.maxDistance) q.maxDistance = *f.maxDistance;
  if (f.updateBudget) q.updateBudgetMs = *f.updateBudget;
  if (f.catchUp) q.catchUpSteps = *f.catchUp;
  if (f.lodPixels) q.lodPixelsPerCell = *f.lodPixels;
  if (f.lodMinimum) q.lodMinimum = *f.lodMinimum;
  if (f.tinyPixels) q.tinyCloudPixels = *f.tinyPixels;
  if (f.lightCellDepth) q.lightCellDepth = *f.lightCellDepth;
  if (f.shadowMapSize) q.shadowMapSize = *f.shadowMapSize;
  if (f.shadowDistance) q.shadowDistance = *f.shadowDistance;
  if (f.noShadows) scene.cloudShadows = false;
  if (f.noInterCloudShadows) q.interCloudShadows = false;
  // Flags that another makes pointless are refused rather than ignored.
  if (f.noClouds && (!f.cloudFiles.empty() || !f.density.empty()))
    throw engine::InputError(std::string("--no-clouds draws no cloud: ") + (f.density.empty() ? "--cloud" : "--density") +
                             " would be ignored");
  if (f.warmUp && !f.density.empty()) throw engine::InputError("--warm-up with --density: a static density is not simulated");
  if (!f.cloudFiles.empty()) {
    scene.clouds.clear();
    scene.densityOf.clear();
    for (const auto& file : f.cloudFiles) {
      vkclouds::CloudDesc cloud;
      throwOnError(vkclouds::loadCloudFile(file.string(), cloud));
      scene.clouds.push_back(cloud);
    }
  }
  if (!f.density.empty()) {
    if (scene.clouds.empty()) scene.clouds.push_back(defaultCloud());
    vkclouds::StaticDensity density;
    throwOnError(vkclouds::loadStaticDensity(f.density.string(), density));
    for (vkclouds::CloudDesc& cloud : scene.clouds) {
      cloud.isStatic = true;
      cloud.staticDensity = density;
    }
  }
  if (f.noClouds) {
    scene.clouds.clear();
    scene.densityOf.clear();
  }
  if (f.warmUp)
    for (vkclouds::CloudDesc& cloud : scene.clouds) cloud.simulation.warmUpSteps = *f.warmUp;
  if (f.densityRadius)
    for (vkclouds::CloudDesc& cloud : scene.clouds) cloud.simulation.densityRadius = 0;  // the quality's radius
}

}  // namespace

ParseResult parseOptions(int argc, char** argv) {
  ParseResult result;
  Options& o = result.options;
  CLI::App app{"vkclouds sky scene: terrain under an analytic sky. Opens a window when a display is available, "
               "otherwise (or with --headless) renders offscreen and writes a PNG."};
  std::filesystem::path sceneFile, gltf;
  std::optional<std::vector<float>> cameraPosition;
  std::optional<float> yaw, pitch, fov, sunAzimuth, sunElevation, exposure;
  app.add_flag("--headless", o.headless, "render offscreen and write --out, even with a display");
  app.add_flag_callback("--no-panel", [&o] { o.panel = false; }, "window: no tuning panel");
  app.add_option("--window-capture", o.windowCapture, "window with --frames: write the last frame, panel included, to this PNG");
  app.add_option("--save-scene", o.saveScene, "window: the file the panel's \"save scene\" writes (it can be changed there)");
  app.add_option("--width", o.width, "output width in pixels")->check(CLI::Range(16u, 8192u));
  app.add_option("--height", o.height, "output height in pixels")->check(CLI::Range(16u, 8192u));
  app.add_option("--frames", o.frames, "headless: render N frames and write the last; window: quit after N frames")
      ->check(CLI::Range(1u, 1000000u));
  app.add_option("--frame-seconds", o.frameSeconds, "simulated seconds per headless frame")->check(engine::cli::FiniteRange(0.0, 60.0));
  app.add_option("--out", o.out, "PNG written in headless mode");
  app.add_option("--gltf", gltf, "terrain glTF (.gltf or .glb); default: the generated terrain.glb")
      ->check(engine::cli::RegularFile());
  app.add_option("--scene", sceneFile, "scene file (JSON): camera, sun, sky, terrain")->check(engine::cli::RegularFile());
  app.add_option("--device", o.device, "use the Vulkan device whose name contains this text (also $VKCLOUDS_DEVICE)");
  app.add_flag("--validation", o.validation, "enable Vulkan validation and synchronization validation");
  app.add_option("--camera-position", cameraPosition, "camera position x,y,z in metres")->delimiter(',')->expected(3);
  app.add_option("--yaw", yaw, "camera yaw in degrees")->check(engine::cli::FiniteRange(-360.0f, 360.0f));
  app.add_option("--pitch", pitch, "camera pitch in degrees")->check(engine::cli::FiniteRange(-89.0f, 89.0f));
  app.add_option("--fov", fov, "vertical field of view in degrees")->check(engine::cli::FiniteRange(1.0f, 170.0f));
  app.add_option("--sun-azimuth", sunAzimuth, "sun azimuth in degrees")->check(engine::cli::FiniteRange(-360.0f, 360.0f));
  app.add_option("--sun-elevation", sunElevation, "sun elevation in degrees")->check(engine::cli::FiniteRange(-90.0f, 90.0f));
  app.add_option("--exposure", exposure, "tonemap exposure")->check(engine::cli::FiniteRange(0.001f, 1000.0f));
  std::optional<float> terrainDetail;
  app.add_option("--terrain-detail", terrainDetail,
                 "terrain level-of-detail scale: above 1 keeps finer levels further away (1: the asset's pixel error)")
      ->check(engine::cli::FiniteRange(0.01f, 100.0f));
  CloudFlags cloudFlags;
  addCloudFlags(app, cloudFlags, o);

  try {
    engine::cli::refuseEmptyValues(argc, argv);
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
    o.scene.clouds = {defaultCloud()};
    if (!sceneFile.empty()) applySceneFile(sceneFile, o.scene);
    applyCloudFlags(cloudFlags, o.scene);
    if (!gltf.empty()) o.scene.terrain = gltf;
    if (terrainDetail) o.scene.terrainDetail = *terrainDetail;
    engine::requireRegularFile(o.scene.terrain, "terrain (the scene's \"terrain\" or --gltf FILE)");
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
    if (exposure) o.scene.tonemap.exposure = *exposure;
    checkOutputs(o);
  } catch (const engine::InputError& e) {
    std::cerr << "sky_scene: " << e.what() << "\n";
    result.exitCode = 2;
  }
  return result;
}

}  // namespace sky_scene
