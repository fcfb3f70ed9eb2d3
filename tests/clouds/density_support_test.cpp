// The pair support on the GPU against flags computed here from the last two
// states' cld bits: a brick is flagged when a cld voxel of either state lies
// within the kernel radius + 1 of it (density_support.h).
#include <gtest/gtest.h>

#include <algorithm>

#include <glm/glm.hpp>

#include "engine/graph/run_now.h"
#include "modules/clouds/sim/cloud_simulation.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

// The flags of one state, brick by brick, straight from the definition.
std::vector<uint32_t> stateSupport(const CaState& state, const SupportGrid& grid, int margin) {
  const GridSize& g = state.size;
  const int e = static_cast<int>(grid.edge);
  std::vector<uint32_t> flags(grid.count(), 0);
  for (uint32_t bz = 0; bz < grid.bricks.z; ++bz)
    for (uint32_t by = 0; by < grid.bricks.y; ++by)
      for (uint32_t bx = 0; bx < grid.bricks.x; ++bx) {
        const int b[3] = {int(bx), int(by), int(bz)}, n[3] = {int(g.x), int(g.y), int(g.z)};
        int lo[3], hi[3];
        for (int axis = 0; axis < 3; ++axis) {
          lo[axis] = std::max(b[axis] * e - margin, 0);
          hi[axis] = std::min((b[axis] + 1) * e + margin, n[axis]);
        }
        bool found = false;
        for (int z = lo[2]; z < hi[2]; ++z)
          for (int y = lo[1]; y < hi[1]; ++y)
            for (int x = lo[0]; x < hi[0]; ++x) found = found || state.cld[g.index(x, y, z)] != 0;
        flags[grid.bricks.index(bx, by, bz)] = found ? 1u : 0u;
      }
  return flags;
}

class DensitySupportTest : public engine::testing::GpuTestWith<CloudKernels> {
 protected:
  // The flags the GPU computes for the start state `state`.
  std::vector<uint32_t> gpuSupport(const CaState& state, uint32_t radius) {
    SimulationSettings settings;
    settings.ca.size = state.size;
    settings.densityRadius = radius;
    settings.dynamics = false;
    CloudSimulation simulation(context(), shared(), settings, "support of a given state", &state);
    engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addFramePasses(graph, 0.0); });
    return simulation.readPairSupport();
  }

  // A state holding only scattered single cld voxels, against the definition.
  void expectScatteredVoxelsFlagTheirBricks(const GridSize& size, uint32_t radius, uint32_t oneIn) {
    CaState state(size);
    uint32_t seeds = 0;
    for (uint32_t i = 0; i < size.voxels(); ++i)
      if ((i * 2654435761u) % oneIn == 0u) {
        state.cld[i] = 1;
        ++seeds;
      }
    ASSERT_GE(seeds, 8u);
    const std::vector<uint32_t> expected = stateSupport(state, SupportGrid::of(size), static_cast<int>(radius) + 1);
    EXPECT_EQ(gpuSupport(state, radius), expected) << size.text() << ", radius " << radius;
    const auto flagged = std::count(expected.begin(), expected.end(), 1u);
    EXPECT_GT(flagged, 0);
    EXPECT_LT(flagged, static_cast<long>(expected.size()));
  }

  // One cld voxel at the margin's distance from brick `b` below or above it on
  // one axis flags the brick; one voxel further it does not.
  void expectTheMarginIsExact(const GridSize& size, uint32_t radius, glm::uvec3 b) {
    const SupportGrid grid = SupportGrid::of(size);
    const int e = static_cast<int>(grid.edge), margin = static_cast<int>(radius) + 1;
    const uint32_t brick = grid.bricks.index(b.x, b.y, b.z);
    for (int axis = 0; axis < 3; ++axis)
      for (bool above : {false, true})
        for (int distance : {margin, margin + 1}) {
          glm::ivec3 voxel = glm::ivec3(b) * e + e / 2;
          voxel[axis] = above ? (int(b[axis]) + 1) * e - 1 + distance : int(b[axis]) * e - distance;
          ASSERT_TRUE(glm::all(glm::greaterThanEqual(voxel, glm::ivec3(0))) &&
                      glm::all(glm::lessThan(voxel, glm::ivec3(size.x, size.y, size.z))))
              << "pick a brick with room for the voxel";
          CaState state(size);
          state.cld[size.index(voxel.x, voxel.y, voxel.z)] = 1;
          const std::vector<uint32_t> gpu = gpuSupport(state, radius);
          EXPECT_EQ(gpu, stateSupport(state, grid, margin)) << size.text() << ", voxel " << voxel.x << "," << voxel.y << "," << voxel.z;
          EXPECT_EQ(gpu[brick], distance == margin ? 1u : 0u)
              << size.text() << ", axis " << axis << (above ? " above" : " below") << ", distance " << distance;
        }
  }

  // Steps the cloud one step a frame and checks the flags after every frame.
  void expectSupportFollowsTheStates(const SimulationSettings& settings, int frames) {
    CloudSimulation simulation(context(), shared(), settings, "support test");
    const SupportGrid grid = SupportGrid::of(settings.ca.size);
    const int margin = static_cast<int>(settings.densityRadius) + 1;
    std::vector<uint32_t> previous;
    uint32_t flagged = 0;
    for (int frame = 0; frame <= frames; ++frame) {
      engine::runGraphNow(context(), [&](engine::RenderGraph& graph) { simulation.addFramePasses(graph, frame * 0.1); });
      ASSERT_EQ(simulation.steps(), uint64_t(frame));
      const std::vector<uint32_t> current = stateSupport(simulation.readState(), grid, margin);
      std::vector<uint32_t> expected = current;
      if (frame > 0)
        for (std::size_t i = 0; i < expected.size(); ++i) expected[i] |= previous[i];
      const std::vector<uint32_t> gpu = simulation.readPairSupport();
      ASSERT_EQ(gpu.size(), expected.size());
      for (std::size_t i = 0; i < gpu.size(); ++i) ASSERT_EQ(gpu[i], expected[i]) << "frame " << frame << ", brick " << i;
      flagged = static_cast<uint32_t>(std::count(gpu.begin(), gpu.end(), 1u));
      previous = current;
    }
    EXPECT_GT(flagged, 0u) << "a cloud must have formed";
    EXPECT_LT(flagged, grid.count()) << "some bricks must stay clear, or this tests nothing";
  }
};

TEST_F(DensitySupportTest, AVoxelAtTheMarginsDistanceFlagsABrickAndOneFurtherDoesNot) {
  expectTheMarginIsExact({48, 32, 40}, 1, {5, 3, 4});    // 4-voxel bricks, margin 2
  expectTheMarginIsExact({60, 44, 52}, 4, {7, 5, 6});    // 4-voxel bricks, margin 5: more than a brick
  expectTheMarginIsExact({300, 64, 64}, 2, {13, 1, 1});  // 19-voxel brick [247, 266) across the chunks' edge at 256
}

TEST_F(DensitySupportTest, ScatteredVoxelsFlagExactlyTheBricksWithinTheMargin) {
  expectScatteredVoxelsFlagTheirBricks({48, 32, 40}, 1, 211);    // 4-voxel bricks, margin 2
  expectScatteredVoxelsFlagTheirBricks({60, 44, 52}, 4, 1499);   // 4-voxel bricks, margin 5: a brick's range spans three more
  expectScatteredVoxelsFlagTheirBricks({300, 40, 40}, 2, 8009);  // 19-voxel bricks across word edges, two chunks, margin 3
  expectScatteredVoxelsFlagTheirBricks({256, 40, 36}, 3, 4001);  // 16-voxel bricks, one whole chunk of 8 words, margin 4
  expectScatteredVoxelsFlagTheirBricks({520, 36, 36}, 2, 9001);  // 33-voxel bricks, chunks of 8, 8 and 1 words
  expectScatteredVoxelsFlagTheirBricks({33, 5, 7}, 0, 131);      // a partial word, margin 1
}

TEST_F(DensitySupportTest, FourVoxelBricksOnAGridAFewWordsWide) {
  SimulationSettings settings;
  settings.ca.size = {48, 32, 40};  // 4-voxel bricks, 2 words a row
  settings.ca.shape = {{{0.5f, 0.45f, 0.5f}, {0.22f, 0.2f, 0.22f}}};
  expectSupportFollowsTheStates(settings, 10);
}

TEST_F(DensitySupportTest, BricksAcrossWordEdgesOnARowOfTwoChunks) {
  SimulationSettings settings;
  settings.ca.size = {300, 12, 20};  // 19-voxel bricks; 10 words a row, ORed 8 at a time
  settings.ca.shape = {{{0.5f, 0.5f, 0.5f}, {0.45f, 0.4f, 0.4f}}};
  settings.densityRadius = 2;
  expectSupportFollowsTheStates(settings, 6);
}

TEST_F(DensitySupportTest, WindCarriesTheFlagsDownwind) {
  SimulationSettings settings;
  settings.ca.size = {40, 24, 64};
  settings.ca.shape = {{{0.5f, 0.4f, 0.3f}, {0.3f, 0.3f, 0.2f}}};
  settings.ca.wind = {true, 0.5, 1.0, {}};
  settings.densityRadius = 0;
  expectSupportFollowsTheStates(settings, 8);
}

}  // namespace
}  // namespace clouds
