#pragma once
// sky_scene's two ways to run: headless (offscreen, writes a PNG) here, and
// in a window with the tuning panel (sky_window.h, which links Dear ImGui).
#include "samples/sky_scene/sky_options.h"

namespace sky_scene {

// A display to open a window on: $DISPLAY or $WAYLAND_DISPLAY set and not empty.
bool displayAvailable();

// Renders --frames frames offscreen and writes --out (and the other outputs asked for); prints the device and
// the per-pass GPU times. Returns 0, or 1 when validation reported anything.
int runHeadless(const Options& options);

}  // namespace sky_scene
