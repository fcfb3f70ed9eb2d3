#include "tools/terrain_gen/terrain_chunks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace terrain {
namespace {

struct GridPoint {
  int i, j;
};

// Twice the signed area of (a, b, c) in grid coordinates, positive when the
// triangle faces +y with the engine's axes (x = i, z = j).
long twiceArea(GridPoint a, GridPoint b, GridPoint c) {
  return long(b.j - a.j) * (c.i - a.i) - long(b.i - a.i) * (c.j - a.j);
}

class MeshBuilder {
 public:
  explicit MeshBuilder(const Heightfield& field) : field_(field) {}

  void triangle(GridPoint a, GridPoint b, GridPoint c) {
    const long area = twiceArea(a, b, c);
    if (area == 0) throw std::logic_error("terrain chunk: degenerate triangle");
    if (area < 0) std::swap(b, c);
    for (GridPoint p : {a, b, c}) mesh_.indices.push_back(vertex(p));
  }

  ChunkMesh take() { return std::move(mesh_); }

 private:
  uint32_t vertex(GridPoint p) {
    const auto grid = static_cast<uint32_t>(p.j * field_.n + p.i);
    auto [it, added] = local_.try_emplace(grid, static_cast<uint32_t>(mesh_.gridVertices.size()));
    if (added) mesh_.gridVertices.push_back(grid);
    return it->second;
  }

  const Heightfield& field_;
  ChunkMesh mesh_;
  std::map<uint32_t, uint32_t> local_;
};

}  // namespace

ChunkMesh chunkMesh(const Heightfield& field, const ChunkRect& chunk, int step) {
  if (step < 1 || (step > 1 && (step % 2 != 0 || chunk.width % step != 0 || chunk.depth % step != 0)))
    throw std::invalid_argument("terrain chunk " + std::to_string(chunk.width) + "x" + std::to_string(chunk.depth) +
                                ": a level's step must be 1, or even and divide both sides (got " + std::to_string(step) + ")");
  MeshBuilder builder(field);
  const int iEnd = chunk.i0 + chunk.width, jEnd = chunk.j0 + chunk.depth;
  for (int j = jEnd - step; j >= chunk.j0; j -= step)
    for (int i = chunk.i0; i < iEnd; i += step) {
      const bool onEdge[4] = {j == chunk.j0, i + step == iEnd, j + step == jEnd, i == chunk.i0};  // -z, +x, +z, -x
      if (step == 1 || !(onEdge[0] || onEdge[1] || onEdge[2] || onEdge[3])) {
        builder.triangle({i, j}, {i, j + step}, {i + step, j});
        builder.triangle({i + step, j}, {i, j + step}, {i + step, j + step});
        continue;
      }
      // The cell's outline, corner to corner, with every grid vertex of its sides on the chunk's edge.
      std::vector<GridPoint> outline;
      const GridPoint corners[4] = {{i, j}, {i + step, j}, {i + step, j + step}, {i, j + step}};
      for (int side = 0; side < 4; ++side) {
        const GridPoint from = corners[side], to = corners[(side + 1) % 4];
        const int parts = onEdge[side] ? step : 1;
        for (int k = 0; k < parts; ++k)
          outline.push_back({from.i + (to.i - from.i) * k / parts, from.j + (to.j - from.j) * k / parts});
      }
      const GridPoint centre{i + step / 2, j + step / 2};
      for (std::size_t k = 0; k < outline.size(); ++k) builder.triangle(centre, outline[k], outline[(k + 1) % outline.size()]);
    }
  return builder.take();
}

float chunkError(const Heightfield& field, const ChunkRect& chunk, const ChunkMesh& mesh) {
  float error = 0.0f;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    GridPoint p[3];
    float h[3];
    for (int k = 0; k < 3; ++k) {
      const uint32_t grid = mesh.gridVertices[mesh.indices[t + k]];
      p[k] = {static_cast<int>(grid % uint32_t(field.n)), static_cast<int>(grid / uint32_t(field.n))};
      h[k] = field.at(p[k].i, p[k].j);
    }
    const double area = double(twiceArea(p[0], p[1], p[2]));
    const int iLo = std::max(chunk.i0, std::min({p[0].i, p[1].i, p[2].i}));
    const int iHi = std::min(chunk.i0 + chunk.width, std::max({p[0].i, p[1].i, p[2].i}));
    const int jLo = std::max(chunk.j0, std::min({p[0].j, p[1].j, p[2].j}));
    const int jHi = std::min(chunk.j0 + chunk.depth, std::max({p[0].j, p[1].j, p[2].j}));
    for (int j = jLo; j <= jHi; ++j)
      for (int i = iLo; i <= iHi; ++i) {
        // Barycentric weights of the grid vertex; inside (or on) the triangle when all are >= 0.
        const GridPoint q{i, j};
        const double w0 = double(twiceArea(q, p[1], p[2])) / area, w1 = double(twiceArea(p[0], q, p[2])) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
        const double surface = w0 * h[0] + w1 * h[1] + w2 * h[2];
        error = std::max(error, static_cast<float>(std::abs(surface - field.at(i, j))));
      }
  }
  return error;
}

}  // namespace terrain
