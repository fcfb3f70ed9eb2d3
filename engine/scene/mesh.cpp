#include "engine/scene/mesh.h"

#include <unordered_set>

namespace engine {

void computeNormals(MeshData& mesh, uint32_t firstIndex, uint32_t indexCount) {
  std::unordered_set<uint32_t> touched;
  for (uint32_t i = firstIndex; i < firstIndex + indexCount; ++i) touched.insert(mesh.indices[i]);
  for (uint32_t v : touched) mesh.vertices[v].normal = glm::vec3(0.0f);
  for (uint32_t i = firstIndex; i + 2 < firstIndex + indexCount; i += 3) {
    Vertex& a = mesh.vertices[mesh.indices[i]];
    Vertex& b = mesh.vertices[mesh.indices[i + 1]];
    Vertex& c = mesh.vertices[mesh.indices[i + 2]];
    // The cross product's length is twice the area: larger faces weigh more.
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    a.normal += face;
    b.normal += face;
    c.normal += face;
  }
  for (uint32_t v : touched) {
    const float length = glm::length(mesh.vertices[v].normal);
    mesh.vertices[v].normal = length > 0.0f ? mesh.vertices[v].normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

}  // namespace engine
