#pragma once
// CPU-side triangle meshes as loaded from glTF: one vertex and index array
// for the whole scene, primitives as index ranges with a material.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace engine {

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  glm::vec4 color{1.0f};
};

struct TextureData {
  std::string name;
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // 8-bit sRGB, rows top to bottom
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  int32_t baseColorTexture = -1;  // index into MeshData::textures
  bool doubleSided = false;       // glTF doubleSided: draw back faces too
};

struct Primitive {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  uint32_t material = 0;
  glm::vec3 boundsMin{0.0f};  // world space, for culling
  glm::vec3 boundsMax{0.0f};
  int32_t lodGroup = -1;      // index into MeshData::lodGroups, or -1: always drawn
  uint32_t lodLevel = 0;      // 0: the finest
};

// Primitives that are levels of detail of one object (glTF MSFT_lod): one level is drawn at a time.
struct LodGroup {
  std::vector<float> coverage;  // per level, the least screen coverage it is drawn at (MSFT_screencoverage)
  // The viewport height (pixels) the thresholds were chosen for, so a level
  // keeps its pixel error on any screen (visibleFrontToBack); 0: thresholds
  // taken as they are, whatever the resolution.
  float viewportHeight = 0.0f;
  glm::vec3 boundsMin{0.0f};    // world space, of all its levels
  glm::vec3 boundsMax{0.0f};
};

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<Primitive> primitives;
  std::vector<Material> materials;  // never empty once loaded: index 0 is the default
  std::vector<TextureData> textures;
  std::vector<LodGroup> lodGroups;
};

// Area-weighted vertex normals for the triangles in [firstIndex, firstIndex + count).
void computeNormals(MeshData& mesh, uint32_t firstIndex, uint32_t indexCount);

}  // namespace engine
