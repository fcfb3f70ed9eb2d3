// The composite order of clouds: apart far to near, interpenetrating ones as
// one unit, large clusters split by distance.
#include <gtest/gtest.h>

#include "modules/clouds/render/cloud_clusters.h"

namespace {

using clouds::CompositeBox;

CompositeBox at(double x, double z, double side = 100.0) { return {{x, 0.0, z}, {side, side, side}}; }

TEST(CompositeUnits, BoxesApartAreDrawnOneByOneFarthestFirst) {
  const std::vector<CompositeBox> boxes = {at(0, -500), at(0, -2000), at(300, -1000)};
  const auto units = clouds::compositeUnits(boxes, glm::dvec3(0.0), 4);
  ASSERT_EQ(units.size(), 3u);
  EXPECT_EQ(units[0], std::vector<std::size_t>{1});
  EXPECT_EQ(units[1], std::vector<std::size_t>{2});
  EXPECT_EQ(units[2], std::vector<std::size_t>{0});
}

TEST(CompositeUnits, InterpenetratingBoxesAndChainsFormOneUnit) {
  // 0 and 1 overlap, 1 and 2 overlap (0 and 2 do not): one chain; 3 is apart; faces that meet (up to rounding) do not count.
  const std::vector<CompositeBox> boxes = {at(0, -1000), at(50, -1000), at(120, -1000), at(1000, -1000),
                                           at(1100 - 1e-6, -1000)};
  const auto units = clouds::compositeUnits(boxes, glm::dvec3(0.0), 4);
  ASSERT_EQ(units.size(), 3u);
  std::size_t chain = 0;
  for (const auto& unit : units) chain = std::max(chain, unit.size());
  EXPECT_EQ(chain, 3u);
}

TEST(CompositeUnits, AClusterLargerThanAUnitIsSplitByDistance) {
  std::vector<CompositeBox> boxes;
  for (int i = 0; i < 6; ++i) boxes.push_back(at(0, -1000.0 - 50.0 * i));  // a chain away from the eye
  const auto units = clouds::compositeUnits(boxes, glm::dvec3(0.0), 4);
  ASSERT_EQ(units.size(), 2u);
  EXPECT_EQ(units[0], (std::vector<std::size_t>{5, 4, 3, 2})) << "the four farthest first";
  EXPECT_EQ(units[1], (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(clouds::compositeUnits(boxes, glm::dvec3(0.0), 1).size(), 6u) << "one a unit: no clusters";
}

}  // namespace
