#include "engine/scene/gltf_file.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <tiny_gltf.h>

#include "engine/core/input_error.h"
#include "engine/platform/file_input.h"
#include "engine/scene/json_object.h"

namespace engine {
namespace {

// The JSON chunk of a .glb (12-byte header, then chunks of length, type and data), or empty when the header
// is not one: tinygltf then says what is wrong with it.
std::string_view glbJsonChunk(const std::vector<unsigned char>& bytes) {
  auto word = [&](std::size_t offset) {
    uint32_t value = 0;
    std::memcpy(&value, bytes.data() + offset, sizeof(value));
    return value;  // glb is little-endian, as every machine vkclouds runs on
  };
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0 || word(16) != 0x4E4F534Au /* "JSON" */)
    return {};
  const std::size_t length = std::min<std::size_t>(word(12), bytes.size() - 20);
  return {reinterpret_cast<const char*>(bytes.data()) + 20, length};
}

// tinygltf's reader of external buffers and images: regular files only, at most glTF's 4 GiB (its own
// reader blocks on a FIFO and tries to allocate the "size" of a folder).
bool readExternalFile(std::vector<unsigned char>* out, std::string* error, const std::string& path, void*) {
  try {
    *out = readRegularFile(path, "external file", UINT32_MAX);
    return true;
  } catch (const InputError& e) {
    if (error) *error += std::string(e.what()) + "\n";
    return false;
  }
}

// Whether an external file exists, without opening it (tinygltf's own opens it, which blocks on a FIFO).
bool externalFileExists(const std::string& path, void*) {
  std::error_code error;
  return std::filesystem::exists(path, error);
}

// tinygltf reads a negative or fractional byteOffset, byteStride, byteLength or count of a buffer, view or accessor
// as 0 or as something else than written, so the geometry would come out silently wrong: refused by name here.
// JSON that does not parse is left to tinygltf, which says what is wrong with it.
void refuseSizesThatAreNotWholeNumbers(std::string_view json, const std::string& file) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception&) {
    return;
  }
  if (!doc.is_object()) return;
  for (const char* array : {"buffers", "bufferViews", "accessors"}) {
    const auto items = doc.find(array);
    if (items == doc.end() || !items->is_array()) continue;
    for (std::size_t i = 0; i < items->size(); ++i) {
      const nlohmann::json& item = (*items)[i];
      if (!item.is_object()) continue;
      for (const char* key : {"byteOffset", "byteStride", "byteLength", "count"}) {
        const auto value = item.find(key);
        if (value != item.end() && value->is_number() && !value->is_number_unsigned())
          throw InputError("glTF '" + file + "': " + array + "[" + std::to_string(i) + "]." + key + " is " + value->dump() +
                           ": a size or count is a whole number, 0 or more");
      }
    }
  }
}

}  // namespace

int jsonNestingDepth(std::string_view json, int limit) {
  int depth = 0, deepest = 0;
  bool inString = false, escaped = false;
  for (const char c : json) {
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

void readGltfModel(const std::filesystem::path& path, tinygltf::Model& model, std::string& warnings) {
  const std::string file = path.string();
  const std::vector<unsigned char> bytes = readRegularFile(path, "glTF", UINT32_MAX);  // glTF's limit

  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool binary = extension == ".glb";
  if (uint32_t version = 2; binary && bytes.size() >= 8 && std::memcmp(bytes.data(), "glTF", 4) == 0 &&
                            (std::memcpy(&version, bytes.data() + 4, sizeof(version)), version != 2))
    throw InputError("glTF '" + file + "': a .glb of version " + std::to_string(version) + "; only version 2 (glTF 2.0) is read");
  const std::string_view json = binary ? glbJsonChunk(bytes) : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  // The outermost object is depth 1 here and depth 0 in parseJson's count: the same limit on both.
  if (jsonNestingDepth(json, kMaxJsonDepth + 1) > kMaxJsonDepth + 1)
    throw InputError("glTF '" + file + "': JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  refuseSizesThatAreNotWholeNumbers(json, file);

  tinygltf::TinyGLTF gltf;
  gltf.SetFsCallbacks({&externalFileExists, &tinygltf::ExpandFilePath, &readExternalFile, &tinygltf::WriteWholeFile, nullptr});
  std::string errors;
  const std::string baseDir = path.parent_path().string();  // external buffers and images are relative to the file
  const auto size = static_cast<unsigned int>(bytes.size());
  const bool ok = binary ? gltf.LoadBinaryFromMemory(&model, &errors, &warnings, bytes.data(), size, baseDir)
                         : gltf.LoadASCIIFromString(&model, &errors, &warnings, json.data(), size, baseDir);
  if (!ok) throw InputError("glTF '" + file + "': " + (errors.empty() ? "could not be parsed" : errors));
}

}  // namespace engine
