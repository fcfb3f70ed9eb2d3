// Turned and mirrored clouds: the map from the world box to the density is a
// turn clockwise seen from above (the density's +x to the world's +z) after
// an optional mirror, exact, invertible, its linear part the direction map.
#include <gtest/gtest.h>

#include "modules/clouds/render/cloud_orientation.h"
#include "shared/cloud_render_interface.h"

namespace {

using clouds::densityCoordinates;
using clouds::worldCoordinates;

TEST(CloudOrientation, AQuarterTurnTakesTheDensitysEastSideSouth) {
  // World +z (south) at the box's middle height: the density's +x side after one turn.
  EXPECT_EQ(densityCoordinates({0.5, 0.5, 1.0}, 1), glm::dvec3(1.0, 0.5, 0.5));
  EXPECT_EQ(densityCoordinates({0.5, 0.25, 0.0}, 1), glm::dvec3(0.0, 0.25, 0.5));
  EXPECT_EQ(densityCoordinates({0.25, 0.375, 0.875}, 0), glm::dvec3(0.25, 0.375, 0.875)) << "0: unturned";
  EXPECT_EQ(densityCoordinates({0.25, 0.375, 0.875}, 4), glm::dvec3(0.75, 0.375, 0.875)) << "4: mirrored in x";
  EXPECT_EQ(densityCoordinates({0.25, 0.375, 0.875}, 2), glm::dvec3(0.75, 0.375, 0.125)) << "2: half a turn";
}

TEST(CloudOrientation, FourQuarterTurnsOrTwoMirrorsAreNone) {
  const glm::dvec3 p(0.125, 0.75, 0.375);
  glm::dvec3 q = p;
  for (int turn = 0; turn < 4; ++turn) q = densityCoordinates(q, 1);
  EXPECT_EQ(q, p);
  EXPECT_EQ(densityCoordinates(densityCoordinates(p, 4), 4), p);
}

TEST(CloudOrientation, EveryOrientationIsExactInvertibleAndItsDirectionsMatch) {
  const glm::vec3 p(0.125f, 0.75f, 0.375f), d(0.5f, -0.25f, 2.0f);
  for (uint32_t o = 0; o < clouds::kOrientations; ++o) {
    EXPECT_EQ(worldCoordinates(densityCoordinates(glm::dvec3(p), o), o), glm::dvec3(p)) << o;
    const glm::vec3 moved = clouds::shared::densityCoordinates(p + d, o) - clouds::shared::densityCoordinates(p, o);
    EXPECT_EQ(moved, clouds::shared::densityDirection(d, o)) << o;
    const clouds::GridSize turned = clouds::orientedGrid({18, 12, 10}, o);
    const clouds::GridSize swapped{10, 12, 18}, same{18, 12, 10};
    EXPECT_EQ(turned, (o & 1u) ? swapped : same) << o;
  }
}

}  // namespace
