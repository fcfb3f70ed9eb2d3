// Fuzzes scene files: JSON text through the parser and the scene reader (camera, sun, sky, terrain): any text
// ends in a scene or an InputError.
#include <cstdint>
#include <string>

#include "engine/core/input_error.h"
#include "engine/scene/json_object.h"
#include "engine/scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json document = engine::parseJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    engine::parseScene(document, "fuzz.json", "/fuzz", {"clouds", "cloud_field", "cloud_quality"});
  } catch (const engine::InputError&) {
  }
  return 0;
}
