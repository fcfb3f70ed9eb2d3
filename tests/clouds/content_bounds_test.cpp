// Where a cloud's density can be non-zero (content_bounds.h): the ray march
// draws only the pixels of that box, so the box must hold every voxel the
// rules can ever give density.
#include <gtest/gtest.h>

#include "modules/clouds/sim/ca_config.h"
#include "modules/clouds/sim/ca_cpu.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/content_bounds.h"
#include "modules/clouds/sim/density.h"
#include "modules/clouds/sim/probability_field.h"
#include "modules/clouds/render/cloud_march_pass.h"

namespace clouds {
namespace {

bool inside(const VoxelBox& box, uint32_t x, uint32_t y, uint32_t z) {
  return glm::all(glm::greaterThanEqual(glm::uvec3(x, y, z), box.min)) && glm::all(glm::lessThan(glm::uvec3(x, y, z), box.max));
}

// Steps the CPU automaton and checks after every step that the smoothed
// density is zero outside `box`; returns how many voxels had density.
std::size_t densityOutside(const CaConfig& config, CaState state, const VoxelBox& box, uint32_t radius, int steps,
                           std::size_t& outside) {
  const ProbabilityField field = ProbabilityField::build(config);
  const CpuAutomaton automaton(config, field);
  const DensityKernel kernel = DensityKernel::make(radius);
  CaState next(config.size);
  std::size_t nonZero = 0;
  outside = 0;
  for (int t = 0; t < steps; ++t) {
    automaton.step(state, next, static_cast<uint32_t>(t));
    std::swap(state, next);
    const std::vector<float> density = smoothDensity(state, kernel);
    for (uint32_t z = 0; z < config.size.z; ++z)
      for (uint32_t y = 0; y < config.size.y; ++y)
        for (uint32_t x = 0; x < config.size.x; ++x) {
          if (density[config.size.index(x, y, z)] == 0.0f) continue;
          ++nonZero;
          // Trilinear sampling reaches one voxel further than the density: the box holds that too.
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec3 p = glm::ivec3(x, y, z) + glm::ivec3(dx, dy, dz);
                if (glm::any(glm::lessThan(p, glm::ivec3(0))) || p.x >= int(config.size.x) || p.y >= int(config.size.y) ||
                    p.z >= int(config.size.z))
                  continue;
                outside += !inside(box, uint32_t(p.x), uint32_t(p.y), uint32_t(p.z));
              }
        }
  }
  return nonZero;
}

CaConfig smallCloud(bool wind) {
  CaConfig config;
  config.size = {40, 24, 30};
  config.shape = {{{0.5f, 0.45f, 0.4f}, {0.25f, 0.3f, 0.2f}}};
  config.probabilities = {0.3, 0.05, 0.02, 1.0};  // a busy cloud: much happens in few steps
  config.wind = {wind, 0.5, 1.0, {}};
  return config;
}

TEST(ContentBounds, WithoutWindTheCloudStaysInTheShapeGrownByTheKernel) {
  const CaConfig config = smallCloud(false);
  const ProbabilityField field = ProbabilityField::build(config);
  const CaState initial = initialState(config, field);
  for (uint32_t radius : {0u, 2u}) {
    const VoxelBox box = simulationContent(config, field, initial, radius);
    ASSERT_FALSE(box.empty());
    // Much smaller than the grid (or it saves nothing), and the shape's voxels plus the margin.
    EXPECT_LT(box.max.x - box.min.x, config.size.x);
    EXPECT_LT(box.max.z - box.min.z, config.size.z);
    std::size_t outside = 0;
    EXPECT_GT(densityOutside(config, initial, box, radius, 40, outside), 0u) << "the cloud formed";
    EXPECT_EQ(outside, 0u) << "radius " << radius;
    // The margin is the kernel radius plus the one voxel of trilinear reach.
    const VoxelBox shape = simulationContent(config, field, initial, 0).grown(0, config.size);
    EXPECT_EQ(box.min.x + radius, shape.min.x);
  }
}

TEST(ContentBounds, WindReachesTheDownwindFace) {
  const CaConfig config = smallCloud(true);
  const ProbabilityField field = ProbabilityField::build(config);
  const CaState initial = initialState(config, field);
  const VoxelBox box = simulationContent(config, field, initial, 1);
  EXPECT_EQ(box.max.z, config.size.z);
  EXPECT_GT(box.min.z, 0u) << "nothing moves upwind";
  std::size_t outside = 0;
  EXPECT_GT(densityOutside(config, initial, box, 1, 60, outside), 0u);
  EXPECT_EQ(outside, 0u);
}

TEST(ContentBounds, AnInitialStateOutsideTheShapeWidensTheBox) {
  const CaConfig config = smallCloud(false);
  const ProbabilityField field = ProbabilityField::build(config);
  CaState initial = initialState(config, field);
  initial.cld[config.size.index(1, 20, 2)] = 1;  // a loaded state (cloudsim --init) may have cloud anywhere
  initial.hum[config.size.index(38, 1, 28)] = 1;
  const VoxelBox box = simulationContent(config, field, initial, 0);
  EXPECT_TRUE(inside(box, 1, 20, 2));
  EXPECT_TRUE(inside(box, 38, 1, 28));
  std::size_t outside = 0;
  densityOutside(config, initial, box, 0, 20, outside);
  EXPECT_EQ(outside, 0u);
}

TEST(ContentBounds, ADensityVolumeKeepsItsNonZeroVoxelsAndOneAround) {
  const GridSize size{8, 6, 5};
  std::vector<float> density(size.voxels(), 0.0f);
  EXPECT_TRUE(densityContent(size, density).empty());
  density[size.index(3, 0, 4)] = 0.5f;
  const VoxelBox box = densityContent(size, density);
  EXPECT_EQ(box.min, glm::uvec3(2, 0, 3));  // clamped to the grid
  EXPECT_EQ(box.max, glm::uvec3(5, 2, 5));
  EXPECT_EQ(VoxelBox::of(size).grown(3, size).max, glm::uvec3(8, 6, 5));
}

// The composite upsamples half-resolution clouds as cloud_composite.frag.glsl
// does: pixel p reads low texels floor((p + 0.5) low / full - 0.5) and the next
// (clamped). Every pixel that reads a texel of the march's area must be in the
// composite's area, or the image would lose it.
TEST(ContentBounds, TheCompositeCoversEveryPixelThatReadsAMarchedTexel) {
  for (const VkExtent2D full : {VkExtent2D{640, 360}, VkExtent2D{161, 91}, VkExtent2D{7, 5}}) {
    const VkExtent2D low{(full.width + 1) / 2, (full.height + 1) / 2};
    for (const VkRect2D lowRect : {VkRect2D{{3, 2}, {1, 1}}, VkRect2D{{0, 0}, {low.width, low.height}},
                                   VkRect2D{{1, 0}, {low.width - 1, 2}}, VkRect2D{{static_cast<int32_t>(low.width) - 1, 1}, {1, 1}}}) {
      const VkRect2D area = upsampledRect(lowRect, low, full);
      auto reads = [&](uint32_t p, uint32_t fullSize, uint32_t lowSize, int32_t first, uint32_t count) {
        const double texel = (p + 0.5) * lowSize / fullSize - 0.5;
        for (int corner : {0, 1}) {
          const int t = std::clamp(static_cast<int>(std::floor(texel)) + corner, 0, static_cast<int>(lowSize) - 1);
          if (t >= first && t < first + static_cast<int>(count)) return true;
        }
        return false;
      };
      for (uint32_t y = 0; y < full.height; ++y)
        for (uint32_t x = 0; x < full.width; ++x) {
          if (!reads(x, full.width, low.width, lowRect.offset.x, lowRect.extent.width) ||
              !reads(y, full.height, low.height, lowRect.offset.y, lowRect.extent.height))
            continue;
          ASSERT_TRUE(int(x) >= area.offset.x && x < area.offset.x + area.extent.width && int(y) >= area.offset.y &&
                      y < area.offset.y + area.extent.height)
              << x << "," << y << " of " << full.width << "x" << full.height;
        }
      EXPECT_LE(area.offset.x + area.extent.width, full.width);
    }
  }
  EXPECT_EQ(upsampledRect({{0, 0}, {0, 0}}, {8, 8}, {16, 16}).extent.width, 0u);
}

}  // namespace
}  // namespace clouds
