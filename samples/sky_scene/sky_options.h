#pragma once
// sky_scene's command line, merged over the scene file (flags win).
#include <filesystem>
#include <optional>
#include <string>

#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

struct Options {
  bool headless = false;
  uint32_t width = 1280;
  uint32_t height = 720;
  uint32_t frames = 0;  // 0: headless renders 1 frame, a window runs until closed
  double frameSeconds = 1.0 / 60.0;  // simulated time per headless frame
  std::filesystem::path out = "sky.png";
  std::filesystem::path outRaw;     // --out-raw: HDR before tonemapping (.npy)
  std::filesystem::path dumpLight;  // --dump-light: the first cloud's light volume (.npy)
  std::filesystem::path timeLapse;  // --time-lapse: a PNG per frame in this folder
  std::filesystem::path frameTimes; // --frame-times: each frame's GPU time per pass (CSV)
  std::filesystem::path dumpClouds; // --dump-clouds: what tools/reference/ renders, in this folder
  std::string device;
  bool validation = false;
  bool panel = true;                                      // window: the tuning panel (--no-panel: none)
  std::filesystem::path saveScene = "sky_scene_saved.json";  // window: where the panel's "save scene" writes first
  std::filesystem::path windowCapture;  // window with --frames: the last frame, panel included, as a PNG
  SceneSettings scene;
};

struct ParseResult {
  Options options;
  std::optional<int> exitCode;  // set when the program should stop (help, or bad input: 2)
};

// Parses flags and the --scene file; prints help or the error itself.
ParseResult parseOptions(int argc, char** argv);

// The cloud sky_scene shows without a scene file: the default cloud, drifting.
vkclouds::CloudDesc defaultCloud();

}  // namespace sky_scene
