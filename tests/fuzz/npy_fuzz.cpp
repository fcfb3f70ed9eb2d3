// Fuzzes .npy reading (densities and CA states): any file ends in an array or an InputError.
#include <cstdint>

#include "engine/core/input_error.h"
#include "engine/scene/npy.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  try {
    engine::readNpy(fuzz::asFile(data, size, ".npy"), std::size_t{1} << 26);
  } catch (const engine::InputError&) {
  }
  return 0;
}
