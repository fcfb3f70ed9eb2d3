// sky_scene: the vkclouds demo. See README.md for the flags.
#include <iostream>

#include "engine/core/input_error.h"
#include "samples/sky_scene/sky_app.h"
#include "samples/sky_scene/sky_options.h"

int main(int argc, char** argv) {
  const sky_scene::ParseResult parsed = sky_scene::parseOptions(argc, argv);
  if (parsed.exitCode) return *parsed.exitCode;
  try {
    return sky_scene::run(parsed.options);
  } catch (const engine::InputError& e) {
    std::cerr << "sky_scene: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sky_scene: error: " << e.what() << "\n";
    return 1;
  }
}
