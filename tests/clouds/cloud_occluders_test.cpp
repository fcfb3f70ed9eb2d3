// Which clouds shadow which: a box above another under a high sun shadows it
// and not the other way round; boxes the sun's rays never join, and boxes
// that interpenetrate, do not; a field bins its boxes so each finds only its
// neighbours, nearest first.
#include <gtest/gtest.h>

#include <cmath>

#include "modules/clouds/render/cloud_occluders.h"

namespace {

using clouds::SunBox;

SunBox boxAt(double x, double y, double z, double side = 500.0) { return {{x, y, z}, {side, 0.6 * side, side}}; }
const glm::dvec3 kHighSun = glm::normalize(glm::dvec3(0.2, 1.0, 0.1));

TEST(CloudOccluders, AboveUnderAHighSunShadowsBelowOnly) {
  const SunBox low = boxAt(0, 1000, 0), high = boxAt(100, 2000, 0);
  EXPECT_TRUE(clouds::castsShadowOn(high, low, kHighSun));
  EXPECT_FALSE(clouds::castsShadowOn(low, high, kHighSun));
  EXPECT_FALSE(clouds::castsShadowOn(high, low, -kHighSun)) << "a sun below the horizon turns the order round";
  EXPECT_TRUE(clouds::castsShadowOn(low, high, -kHighSun));
}

TEST(CloudOccluders, ASideSunShadowsAlongItsDirectionOnly) {
  const glm::dvec3 east = glm::normalize(glm::dvec3(1.0, 0.05, 0.0));
  const SunBox west = boxAt(0, 1000, 0), eastern = boxAt(1500, 1000, 0), north = boxAt(0, 1000, -1500);
  EXPECT_TRUE(clouds::castsShadowOn(eastern, west, east));
  EXPECT_FALSE(clouds::castsShadowOn(west, eastern, east));
  EXPECT_FALSE(clouds::castsShadowOn(north, west, east)) << "apart across the sun: no ray meets both";
  EXPECT_FALSE(clouds::castsShadowOn(boxAt(1500, 1000, 4000), west, east)) << "far to the side";
}

TEST(CloudOccluders, ANeighbourShadowsOnlyUnderASunLowEnoughToReachIt) {
  // Side by side, 200 m apart at one height: a high sun's rays climb out of the box before they reach the neighbour.
  const SunBox west = boxAt(0, 1000, 0), east = boxAt(700, 1000, 0);  // boxes 500 m wide, 300 m tall
  EXPECT_FALSE(clouds::castsShadowOn(east, west, glm::normalize(glm::dvec3(0.3, 0.8, 0.2))));
  EXPECT_TRUE(clouds::castsShadowOn(east, west, glm::normalize(glm::dvec3(0.95, 0.3, 0.0))));
  EXPECT_FALSE(clouds::castsShadowOn(east, west, glm::normalize(glm::dvec3(0.3, 1.0, 0.0)))) << "rises 670 m over the gap";
}

TEST(CloudOccluders, InterpenetratingOrFarApartAcrossTheSunDoNotShadow) {
  const SunBox a = boxAt(0, 1000, 0), b = boxAt(200, 1100, 100);
  EXPECT_FALSE(clouds::castsShadowOn(a, b, kHighSun));
  EXPECT_FALSE(clouds::castsShadowOn(b, a, kHighSun));
  EXPECT_FALSE(clouds::castsShadowOn(boxAt(5000, 2000, 0), a, kHighSun)) << "above but its shadow falls far away";
}

TEST(CloudOccluders, AFieldFindsItsNeighboursNearestFirstWithinTheLimit) {
  // A 30 x 30 field at 1000 m and a second layer right above every tenth cloud; two layers above cloud 0.
  std::vector<SunBox> boxes;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) boxes.push_back(boxAt(i * 800.0, 1000, j * 800.0));
  const std::size_t field = boxes.size();
  for (std::size_t k = 0; k < field; k += 10) boxes.push_back(boxAt(boxes[k].min.x, 2500, boxes[k].min.z));
  boxes.push_back(boxAt(0, 4000, 0));
  const glm::dvec3 up(0.0, 1.0, 0.0);
  const auto occluders = clouds::occludersOf(boxes, up, 8);
  ASSERT_EQ(occluders.size(), boxes.size());
  for (std::size_t k = 1; k < field; ++k)
    EXPECT_EQ(occluders[k], k % 10 == 0 ? std::vector<std::size_t>{field + k / 10} : std::vector<std::size_t>{}) << k;
  EXPECT_EQ(occluders[0], (std::vector<std::size_t>{field, boxes.size() - 1})) << "the nearer layer first";
  EXPECT_EQ(clouds::occludersOf(boxes, up, 1)[0], std::vector<std::size_t>{field}) << "the limit keeps the nearest";
  EXPECT_TRUE(occluders[boxes.size() - 1].empty()) << "nothing is above the top";
}

TEST(CloudOccluders, LightsComeAfterWhatShadowsThemEvenWhereTheirCentresSayOtherwise) {
  // A tall box, and beside it a flat one whose centre is lower along the sun but which a steep sun's rays from the
  // tall box's foot still reach: the flat one shadows the tall one and must be lit first.
  const glm::dvec3 sun = glm::normalize(glm::dvec3(1.0, 10.0, 0.0));
  const std::vector<SunBox> boxes = {{{0.0, 0.0, 0.0}, {100.0, 1000.0, 100.0}}, {{110.0, -500.0, 0.0}, {100.0, 1000.0, 100.0}}};
  ASSERT_TRUE(clouds::castsShadowOn(boxes[1], boxes[0], sun));
  ASSERT_LT(glm::dot(boxes[1].center(), sun), glm::dot(boxes[0].center(), sun));
  const auto occluders = clouds::occludersOf(boxes, sun, 8);
  EXPECT_EQ(clouds::lightingOrder(boxes, 2, occluders, sun), (std::vector<std::size_t>{1, 0}));
  // A cycle (long boxes can form one) is broken at its box nearest the sun; every box is lit once.
  const std::vector<SunBox> three = {boxAt(0, 1000, 0), boxAt(0, 2000, 0), boxAt(0, 3000, 0)};
  const std::vector<std::vector<std::size_t>> cycle = {{1}, {2}, {0}};
  EXPECT_EQ(clouds::lightingOrder(three, 3, cycle, glm::dvec3(0.0, 1.0, 0.0)), (std::vector<std::size_t>{2, 1, 0}));
}

TEST(CloudOccluders, TheSunlitMapCoversTheWholeShadowOfTheBox) {
  const SunBox box = boxAt(300, 1500, -700);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.6, 0.5, -0.3));
  const clouds::ShadowMapFrame frame = clouds::sunlitFrame(box, sun, 25.0);
  EXPECT_GE(frame.texels, 8u);
  EXPECT_LE(frame.texels, 256u);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p = box.min + box.size * glm::dvec3(corner & 1, (corner >> 1) & 1, corner >> 2);
    const glm::dvec4 uv = frame.worldToMap * glm::dvec4(p, 1.0);
    const double margin = 1.5 / frame.texels;  // two texels to spare, less half a texel of snapping
    EXPECT_GE(std::min(uv.x, uv.y), margin) << corner;
    EXPECT_LE(std::max(uv.x, uv.y), 1.0 - margin) << corner;
  }
  EXPECT_EQ(clouds::sunlitFrame(boxAt(0, 0, 0, 1e5), sun, 1.0).texels, 256u) << "at most 256 texels";
}

}  // namespace
