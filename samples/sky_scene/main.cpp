// sky_scene: the vkclouds demo. See README.md for the flags.
#include <iostream>

#include "engine/core/input_error.h"
#include "samples/sky_scene/sky_app.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_window.h"

int main(int argc, char** argv) {
  const sky_scene::ParseResult parsed = sky_scene::parseOptions(argc, argv);
  if (parsed.exitCode) return *parsed.exitCode;
  try {
    const sky_scene::Options& options = parsed.options;
    if (!options.headless && sky_scene::displayAvailable()) return sky_scene::runWindowed(options);
    if (!options.headless)
      std::cout << "no display found ($DISPLAY unset or empty): rendering headless to " << options.out.string() << "\n";
    return sky_scene::runHeadless(options);
  } catch (const engine::InputError& e) {
    std::cerr << "sky_scene: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sky_scene: error: " << e.what() << "\n";
    return 1;
  }
}
