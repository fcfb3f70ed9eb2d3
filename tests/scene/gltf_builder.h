#pragma once
// Builds small glTF files for loader tests, good and deliberately broken.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace engine::testing {

inline std::string base64(const std::vector<uint8_t>& data) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const uint32_t chunk = (uint32_t{data[i]} << 16) | (i + 1 < data.size() ? uint32_t{data[i + 1]} << 8 : 0) |
                           (i + 2 < data.size() ? data[i + 2] : 0);
    out += kDigits[(chunk >> 18) & 63];
    out += kDigits[(chunk >> 12) & 63];
    out += i + 1 < data.size() ? kDigits[(chunk >> 6) & 63] : '=';
    out += i + 2 < data.size() ? kDigits[chunk & 63] : '=';
  }
  return out;
}

class GltfBuilder {
 public:
  static constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125;

  GltfBuilder() {
    doc_["asset"] = {{"version", "2.0"}};
    for (const char* key : {"bufferViews", "accessors", "meshes", "nodes", "materials"}) doc_[key] = nlohmann::json::array();
  }

  template <typename T>
  int view(const std::vector<T>& values) {
    while (bin_.size() % 4) bin_.push_back(0);
    const std::size_t offset = bin_.size();
    bin_.resize(offset + values.size() * sizeof(T));
    std::memcpy(bin_.data() + offset, values.data(), values.size() * sizeof(T));
    doc_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    return static_cast<int>(doc_["bufferViews"].size() - 1);
  }

  int accessor(int view, int componentType, const std::string& type, std::size_t count, bool normalized = false) {
    doc_["accessors"].push_back({{"bufferView", view}, {"componentType", componentType}, {"type", type}, {"count", count},
                                 {"normalized", normalized}});
    return static_cast<int>(doc_["accessors"].size() - 1);
  }

  int floats(const std::vector<float>& values, const std::string& type, int components) {
    return accessor(view(values), kFloat, type, values.size() / components);
  }

  // A primitive: attributes by name, optional indices, mode (4 = triangles).
  nlohmann::json primitive(const nlohmann::json& attributes, int indices = -1, int mode = 4, int material = -1) {
    nlohmann::json p = {{"attributes", attributes}, {"mode", mode}};
    if (indices >= 0) p["indices"] = indices;
    if (material >= 0) p["material"] = material;
    return p;
  }

  int mesh(const std::string& name, const std::vector<nlohmann::json>& primitives) {
    doc_["meshes"].push_back({{"name", name}, {"primitives", primitives}});
    return static_cast<int>(doc_["meshes"].size() - 1);
  }

  int node(const nlohmann::json& node) {
    doc_["nodes"].push_back(node);
    return static_cast<int>(doc_["nodes"].size() - 1);
  }

  void scene(const std::vector<int>& roots) {
    doc_["scenes"] = {{{"nodes", roots}}};
    doc_["scene"] = 0;
  }

  nlohmann::json& doc() { return doc_; }

  // Writes `file` (.gltf) with the buffer embedded as a data URI, or beside it as a .bin.
  void write(const std::filesystem::path& file, bool embedBuffer = true) {
    nlohmann::json doc = doc_;
    if (embedBuffer) {
      doc["buffers"] = {{{"byteLength", bin_.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin_)}}};
    } else {
      const std::filesystem::path bin = std::filesystem::path(file).replace_extension(".bin");
      std::ofstream(bin, std::ios::binary).write(reinterpret_cast<const char*>(bin_.data()), static_cast<std::streamsize>(bin_.size()));
      doc["buffers"] = {{{"byteLength", bin_.size()}, {"uri", bin.filename().string()}}};
    }
    std::ofstream(file) << doc.dump(2);
  }

 private:
  nlohmann::json doc_;
  std::vector<uint8_t> bin_;
};

}  // namespace engine::testing
