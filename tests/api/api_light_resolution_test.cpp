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
  makeContext(vkclouds::Quality{});
  const vkclouds::CloudId id = add(fineCloud());
  EXPECT_EQ(status(id).lightCells, kCoarse) << "at medium a light cell spans 3 optical depths, as the default 64^3 cloud's";

  vkclouds::Optics dense;
  dense.extinction = 0.08;
  ASSERT_TRUE(clouds_->setOptics(id, dense).ok());
  EXPECT_EQ(status(id).lightCells, kHalf) << "twice as dense: a quarter-scale cell would span 6";

  vkclouds::Placement wide;
  wide.center = {0.0f, 1200.0f, -6000.0f};
  wide.size = {1200.0f, 800.0f, 1200.0f};
  ASSERT_TRUE(clouds_->setPlacement(id, wide).ok());
  EXPECT_EQ(status(id).lightCells, kCoarse) << "in a box half as large the dense cloud's cells are as deep as before";

  vkclouds::Quality off;
  off.lightCellDepth = 0.0;
  ASSERT_TRUE(clouds_->setQuality(off).ok());
  EXPECT_EQ(status(id).lightCells, kHalf) << "0: the light scale alone";
  EXPECT_GT(frame(0.0).lightUpdates, 0u) << "the rebuilt light is lit";
}

}  // namespace
}  // namespace api_test
