// A large grid's light resolution follows the optical depth of its cells
// (Quality::lightCellDepth), through the public API: at creation, when the
// optics, the box or the knob change.
#include <gtest/gtest.h>

#include "tests/api/api_scene_fixture.h"

namespace api_test {
namespace {

constexpr uint64_t kCoarse = 32ull * 32 * 32, kHalf = 64ull * 64 * 64;  // a 128^3 grid's light at 1/4 and at 1/2

// A 128^3 cloud in the default cloud's box: 18.75 m cells, 0.75 optical depths each at the default extinction.
vkclouds::CloudDesc fineCloud() {
  vkclouds::CloudDesc cloud = cloudAt(0.0f, 6000.0f);
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 128;
  cloud.placement.size = {2400.0f, 1600.0f, 2400.0f};
  return cloud;
}

TEST_F(ApiSceneTest, AFineGridGetsTheLightCellsOfACoarseOneInTheSameBox) {
  vkclouds::Quality quality;
  makeContext(quality);
  const vkclouds::CloudId id = add(fineCloud());
  EXPECT_EQ(status(id).lightCells, kHalf) << "medium allows 1.5 optical depths a light cell: at 1/4 it would span 3";
  quality.lightCellDepth = 3.0;  // low's
  ASSERT_TRUE(clouds_->setQuality(quality).ok());
  EXPECT_EQ(status(id).lightCells, kCoarse) << "a light cell of 3 optical depths, as the default 64^3 cloud's at 1/2";

  vkclouds::Optics dense;
  dense.extinction = 0.08;
  ASSERT_TRUE(clouds_->setOptics(id, dense).ok());
  EXPECT_EQ(status(id).lightCells, kHalf) << "twice as dense: a quarter-scale cell would span 6";

  vkclouds::Placement smaller;
  smaller.center = {0.0f, 1200.0f, -6000.0f};
  smaller.size = {1200.0f, 800.0f, 1200.0f};
  ASSERT_TRUE(clouds_->setPlacement(id, smaller).ok());
  EXPECT_EQ(status(id).lightCells, kCoarse) << "in a box half as large the dense cloud's cells are as deep as before";

  quality.lightCellDepth = 0.0;
  ASSERT_TRUE(clouds_->setQuality(quality).ok());
  EXPECT_EQ(status(id).lightCells, kHalf) << "0: the light scale alone";
  EXPECT_GT(frame(0.0).lightUpdates, 0u) << "the rebuilt light is lit";
}

}  // namespace
}  // namespace api_test
