#pragma once
#include "samples/sky_scene/sky_options.h"

namespace sky_scene {

// Runs the scene in a window (when a display is available and --headless is
// not given) or headless; prints the device and the per-pass GPU times.
int run(const Options& options);

}  // namespace sky_scene
