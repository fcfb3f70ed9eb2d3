#pragma once
// glTF textures (decoded to RGBA8) and materials (base colour factor and
// texture), with warnings for what vkclouds reads differently or not at all.
#include <functional>
#include <string>
#include <vector>

#include "engine/scene/mesh.h"

namespace tinygltf {
class Model;
}

namespace engine {

using Warn = std::function<void(const std::string&)>;

// One texture per glTF texture; one that cannot be decoded reads as white.
std::vector<TextureData> loadTextures(const tinygltf::Model& model, const Warn& warn);
// Index 0 is the default material; glTF material i is index i + 1.
std::vector<Material> loadMaterials(const tinygltf::Model& model, std::size_t textureCount, const Warn& warn);

}  // namespace engine
