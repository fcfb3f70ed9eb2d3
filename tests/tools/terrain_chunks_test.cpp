// The demo terrain's levels of detail (tools/terrain_gen/terrain_chunks.h):
// every level covers its chunk exactly, faces up, keeps the chunk's edge at
// full resolution (so neighbours at any levels do not crack), and reports
// its height error correctly.
#include "tools/terrain_gen/terrain_chunks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/glm.hpp>

namespace terrain {
namespace {

Heightfield field(int n, float (*height)(int, int)) {
  Heightfield f;
  f.n = n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) f.heights.push_back(height(i, j));
  return f;
}

float rough(int i, int j) { return std::sin(float(i) * 1.7f) * 9.0f + std::cos(float(j) * 2.3f) * 5.0f + float(i * j % 7); }

struct Point {
  int i, j;
  bool operator<(const Point& o) const { return i != o.i ? i < o.i : j < o.j; }
};

TEST(TerrainChunks, EveryLevelTilesItsChunkFacingUpWithAFullResolutionEdge) {
  const Heightfield f = field(33, rough);
  const ChunkRect rect{8, 4, 16, 8};
  for (int step : {1, 2, 4}) {
    const ChunkMesh mesh = chunkMesh(f, rect, step);
    long area = 0;
    std::set<Point> edge;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      Point p[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t g = mesh.gridVertices[mesh.indices[t + k]];
        p[k] = {int(g % 33u), int(g / 33u)};
        ASSERT_TRUE(p[k].i >= rect.i0 && p[k].i <= rect.i0 + rect.width && p[k].j >= rect.j0 && p[k].j <= rect.j0 + rect.depth);
        if (p[k].i == rect.i0 || p[k].i == rect.i0 + rect.width || p[k].j == rect.j0 || p[k].j == rect.j0 + rect.depth)
          edge.insert(p[k]);
      }
      // The face normal in engine axes (x = i, y = height, z = j) must point up (the renderer culls back faces).
      glm::vec3 corner[3];
      for (int k = 0; k < 3; ++k) corner[k] = glm::vec3(float(p[k].i), f.at(p[k].i, p[k].j), float(p[k].j));
      const glm::vec3 normal = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
      ASSERT_GT(normal.y, 0.0f) << "step " << step << " triangle " << t / 3;
      area += std::lround(normal.y);  // twice the triangle's area seen from above
    }
    EXPECT_EQ(area, 2L * rect.width * rect.depth) << "step " << step;  // no gaps, no overlaps
    EXPECT_EQ(edge.size(), std::size_t(2 * (rect.width + rect.depth))) << "every edge vertex, at step " << step;
  }
  EXPECT_EQ(chunkMesh(f, rect, 1).indices.size(), std::size_t(16 * 8 * 6));
  EXPECT_LT(chunkMesh(f, rect, 4).indices.size(), chunkMesh(f, rect, 2).indices.size());
}

TEST(TerrainChunks, ErrorIsTheLargestHeightMissedByTheCoarseSurface) {
  const ChunkRect rect{0, 0, 8, 8};
  const Heightfield plane = field(9, [](int i, int j) { return 3.0f * float(i) - 2.0f * float(j) + 1.0f; });
  for (int step : {1, 2, 4}) EXPECT_NEAR(chunkError(plane, rect, chunkMesh(plane, rect, step)), 0.0f, 1e-4f) << step;
  // A spike on a vertex that only the finest level keeps (not on the edge, not on the coarse lattice).
  Heightfield spike = field(9, [](int, int) { return 0.0f; });
  spike.heights[3 * 9 + 3] = 7.0f;
  EXPECT_EQ(chunkError(spike, rect, chunkMesh(spike, rect, 1)), 0.0f);
  EXPECT_NEAR(chunkError(spike, rect, chunkMesh(spike, rect, 2)), 7.0f, 1e-5f);
  const Heightfield f = field(9, rough);
  EXPECT_EQ(chunkError(f, rect, chunkMesh(f, rect, 1)), 0.0f);
  EXPECT_GT(chunkError(f, rect, chunkMesh(f, rect, 2)), 0.0f);
}

TEST(TerrainChunks, StepsThatDoNotDivideTheChunkAreRefused) {
  const Heightfield f = field(9, rough);
  EXPECT_THROW(chunkMesh(f, {0, 0, 6, 8}, 4), std::invalid_argument);
  EXPECT_THROW(chunkMesh(f, {0, 0, 8, 8}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace terrain
