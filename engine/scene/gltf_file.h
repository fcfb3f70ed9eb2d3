#pragma once
// Reading a .gltf or .glb file into tinygltf's model. tinygltf turns a JSON
// value into its own recursively (extras, extensions), so a document nested
// 10^5 deep would overflow the stack inside it: the nesting is measured on
// the raw text first, without building anything, and refused beyond
// kMaxJsonDepth like every other JSON the engine reads.
#include <filesystem>
#include <string>
#include <string_view>

namespace tinygltf {
class Model;
}

namespace engine {

// The deepest nesting of arrays and objects in `json`, counting only up to
// `limit + 1` (it stops there); brackets inside strings do not count.
int jsonNestingDepth(std::string_view json, int limit);

// Loads `path` (.glb by its extension, else .gltf) into `model`; tinygltf's
// warnings are appended to `warnings`. InputError naming the file when it is
// not a regular file, nests too deep or tinygltf cannot parse it.
void readGltfModel(const std::filesystem::path& path, tinygltf::Model& model, std::string& warnings);

}  // namespace engine
