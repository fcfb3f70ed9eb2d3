#pragma once
// glTF 2.0 (.gltf with external or embedded buffers, and .glb) into MeshData:
// the node hierarchy is flattened into world space; triangles (lists, strips,
// fans, indexed or not) with POSITION, NORMAL (computed when missing),
// TEXCOORD_0 and COLOR_0; baseColorFactor and baseColorTexture.
// Content vkclouds cannot draw (points, lines, Draco, ...) is skipped with a
// warning that names it; malformed files throw InputError naming the file.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/scene/mesh.h"

namespace engine {

struct GltfLoadResult {
  MeshData mesh;
  std::vector<std::string> warnings;
};

GltfLoadResult loadGltf(const std::filesystem::path& path);

}  // namespace engine
