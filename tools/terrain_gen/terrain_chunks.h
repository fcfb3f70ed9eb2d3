#pragma once
// The demo terrain's chunks and their levels of detail. A chunk at level k
// keeps one grid vertex in 2^k inside, but every vertex on its edges, so two
// chunks at any levels share their edge exactly and never crack: interior
// cells are two triangles, edge cells a fan from their centre through the
// full-resolution edge.
#include <cstdint>
#include <vector>

namespace terrain {

// The heightfield: n x n heights, row after row (rows along +z).
struct Heightfield {
  int n = 0;
  std::vector<float> heights;
  float at(int i, int j) const { return heights[static_cast<std::size_t>(j) * n + i]; }
};

// `width` x `depth` cells from cell (i0, j0).
struct ChunkRect {
  int i0 = 0, j0 = 0, width = 0, depth = 0;
};

struct ChunkMesh {
  std::vector<uint32_t> gridVertices;  // grid index j * n + i of each vertex
  std::vector<uint32_t> indices;       // triangles into gridVertices, counter-clockwise seen from above
};

// The chunk at a level whose cells span `step` grid cells (1, or even and
// dividing both sides), rows from +z to -z so a camera at +z looking -z
// draws near triangles first.
ChunkMesh chunkMesh(const Heightfield& field, const ChunkRect& chunk, int step);

// The largest vertical distance, in metres, between a grid height inside the
// chunk and the surface of `mesh` above or below it (0 for the full level).
float chunkError(const Heightfield& field, const ChunkRect& chunk, const ChunkMesh& mesh);

}  // namespace terrain
