// Fuzzes glTF loading (.glb, the terrain format): any file ends in a mesh or an InputError.
#include <cstdint>

#include "engine/core/input_error.h"
#include "engine/scene/gltf_loader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  try {
    engine::loadGltf(fuzz::asFile(data, size, ".glb"));
  } catch (const engine::InputError&) {
  }
  return 0;
}
