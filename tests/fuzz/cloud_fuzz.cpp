// Fuzzes cloud descriptions (a scene's "clouds" entries and --cloud files): JSON text through the parser and the
// cloud reader (CA keys, shape, probabilities, placement, optics): any text ends in a description or an InputError.
#include <cstdint>
#include <string>

#include "engine/core/input_error.h"
#include "engine/scene/json_object.h"
#include "modules/clouds/io/cloud_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json document = engine::parseJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    clouds::parseCloud(engine::JsonObject(document, "fuzz.json"), "/nonexistent-vkclouds-fuzz");
  } catch (const engine::InputError&) {
  }
  return 0;
}
