#pragma once
// Reading glTF accessors into plain arrays with every offset checked against
// its buffer view and buffer (a hostile file must not read out of bounds).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

namespace engine::gltf {

// `what` names the accessor's role in errors, e.g. "POSITION of mesh 'hills'".
// Elements must have between minComponents and maxComponents components;
// missing ones read as (0, 0, 0, 1).
std::vector<glm::vec4> readFloats(const tinygltf::Model& model, int accessor, int minComponents, int maxComponents,
                                  const std::string& what);
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, const std::string& what);

}  // namespace engine::gltf
