// The cloud field generator (vkclouds/cloud_field.h) and its JSON form: the
// clouds land in the area and altitude band, apart unless overlap is allowed,
// the same every time for a seed; a field that cannot fit is refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "vkclouds/cloud_field.h"
#include "vkclouds/cloud_json.h"

namespace {

std::vector<vkclouds::CloudDesc> generate(const vkclouds::CloudField& field) {
  std::vector<vkclouds::CloudDesc> clouds;
  const vkclouds::Error error = vkclouds::generateField(field, clouds);
  EXPECT_TRUE(error.ok()) << error.message();
  return clouds;
}

// How much two boxes overlap on the ground, as a fraction of the narrower one on each axis (the smaller of the two).
float groundOverlap(const vkclouds::Placement& a, const vkclouds::Placement& b) {
  auto axis = [](float ca, float sa, float cb, float sb) {
    return (0.5f * (sa + sb) - std::abs(ca - cb)) / std::min(sa, sb);
  };
  return std::min(axis(a.center.x, a.size.x, b.center.x, b.size.x), axis(a.center.z, a.size.z, b.center.z, b.size.z));
}

float worstOverlap(const std::vector<vkclouds::CloudDesc>& clouds) {
  float worst = -1e9f;
  for (std::size_t i = 0; i < clouds.size(); ++i)
    for (std::size_t j = i + 1; j < clouds.size(); ++j)
      worst = std::max(worst, groundOverlap(clouds[i].placement, clouds[j].placement));
  return worst;
}

TEST(CloudField, PlacesEveryCloudInTheAreaAndBandWithoutOverlap) {
  vkclouds::CloudField field;
  const std::vector<vkclouds::CloudDesc> clouds = generate(field);
  ASSERT_EQ(clouds.size(), field.count);
  for (const vkclouds::CloudDesc& c : clouds) {
    EXPECT_LE(std::abs(c.placement.center.x - field.areaCenterX), 0.5f * field.areaSizeX + 1e-3f);
    EXPECT_LE(std::abs(c.placement.center.z - field.areaCenterZ), 0.5f * field.areaSizeZ + 1e-3f);
    const float bottom = c.placement.center.y - 0.5f * c.placement.size.y;
    EXPECT_GE(bottom, field.altitudeMin - 1e-2f);
    EXPECT_LE(bottom, field.altitudeMax + 1e-2f);
    EXPECT_GE(c.placement.size.x, field.sizeMin.x);
    EXPECT_LE(c.placement.size.x, field.sizeMax.x);
    const uint32_t longest = std::max({c.simulation.gridX, c.simulation.gridY, c.simulation.gridZ});
    EXPECT_GE(longest, field.gridMin);
    EXPECT_LE(longest, field.gridMax);
    EXPECT_GE(c.simulation.warmUpSteps, field.warmUpMin);
    EXPECT_LE(c.simulation.warmUpSteps, field.warmUpMax);
    EXPECT_EQ(c.placement.velocity.x, field.wind.x);
  }
  EXPECT_LE(worstOverlap(clouds), 0.0f) << "no two boxes overlap on the ground";
  EXPECT_NE(clouds[0].simulation.seed, clouds[1].simulation.seed) << "each cloud its own CA";
}

TEST(CloudField, OverlapIsControlled) {
  vkclouds::CloudField field;
  field.count = 80;
  field.areaSizeX = field.areaSizeZ = 9000.0f;
  field.overlap = 0.3f;
  const float worst = worstOverlap(generate(field));
  EXPECT_GT(worst, 0.0f) << "a crowded field uses the overlap it is allowed";
  EXPECT_LE(worst, 0.3f + 1e-4f);
}

TEST(CloudField, TheSameSeedGivesTheSameFieldAndAnotherSeedAnother) {
  vkclouds::CloudField field;
  const std::vector<vkclouds::CloudDesc> a = generate(field), b = generate(field);
  field.seed = 2;
  const std::vector<vkclouds::CloudDesc> c = generate(field);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].placement.center.x, b[i].placement.center.x);
    EXPECT_EQ(a[i].simulation.warmUpSteps, b[i].simulation.warmUpSteps);
  }
  EXPECT_NE(a[0].placement.center.x, c[0].placement.center.x);
}

TEST(CloudField, AFieldThatCannotFitOrHasEmptyRangesIsRefusedByName) {
  vkclouds::CloudField crowded;
  crowded.areaSizeX = crowded.areaSizeZ = 3000.0f;
  std::vector<vkclouds::CloudDesc> clouds;
  vkclouds::Error error = vkclouds::generateField(crowded, clouds);
  EXPECT_EQ(error.code, vkclouds::ErrorCode::InvalidArgument);
  EXPECT_NE(error.what.find("of 64 clouds fit"), std::string::npos) << error.message();
  EXPECT_TRUE(clouds.empty()) << "nothing on failure";

  vkclouds::CloudField backwards;
  backwards.altitudeMin = 2000.0f;
  backwards.altitudeMax = 1000.0f;
  error = vkclouds::generateField(backwards, clouds);
  EXPECT_NE(error.what.find("altitude"), std::string::npos) << error.message();
  vkclouds::CloudField none;
  none.count = 0;
  EXPECT_NE(vkclouds::generateField(none, clouds).what.find("count"), std::string::npos);
  vkclouds::CloudField nan;
  nan.wind.x = std::nanf("");
  EXPECT_NE(vkclouds::generateField(nan, clouds).what.find("wind"), std::string::npos);
}

TEST(CloudField, CloudsShareTheSimulationsAskedFor) {
  vkclouds::CloudField field;
  field.simulations = 8;
  std::vector<vkclouds::CloudDesc> clouds;
  std::vector<uint32_t> densityOf;
  ASSERT_TRUE(vkclouds::generateField(field, clouds, &densityOf).ok());
  ASSERT_EQ(densityOf.size(), clouds.size());
  for (uint32_t i = 0; i < densityOf.size(); ++i) EXPECT_EQ(densityOf[i], i % 8);
  field.simulations = 0;
  ASSERT_TRUE(vkclouds::generateField(field, clouds, &densityOf).ok());
  for (uint32_t i = 0; i < densityOf.size(); ++i) EXPECT_EQ(densityOf[i], i) << "one each";
  field.simulations = 65;
  EXPECT_NE(vkclouds::generateField(field, clouds, &densityOf).what.find("simulations"), std::string::npos);
}

TEST(CloudField, RandomOrientationTurnsTheCloudsWithoutMovingThem) {
  vkclouds::CloudField field;
  field.count = 40;
  field.simulations = 4;
  std::vector<vkclouds::CloudDesc> plain, oriented;
  ASSERT_TRUE(vkclouds::generateField(field, plain).ok());
  field.randomOrientation = true;
  ASSERT_TRUE(vkclouds::generateField(field, oriented).ok());
  ASSERT_EQ(plain.size(), oriented.size());
  bool seen[8] = {};
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(plain[i].placement.center.x, oriented[i].placement.center.x);
    EXPECT_EQ(plain[i].placement.center.z, oriented[i].placement.center.z);
    EXPECT_EQ(plain[i].placement.quarterTurns + plain[i].placement.mirrored, 0u);
    seen[oriented[i].placement.quarterTurns + (oriented[i].placement.mirrored ? 4 : 0)] = true;
  }
  int kinds = 0;
  for (bool s : seen) kinds += s;
  EXPECT_GE(kinds, 6) << "40 clouds take most of the 8 orientations";
}

TEST(CloudFieldJson, ReadsEveryKeyAndNamesABadOne) {
  vkclouds::CloudField field;
  const vkclouds::Error error = vkclouds::parseFieldJson(
      R"({"count": 12, "area": {"center": [100, -200], "size": [5000, 4000]}, "altitude": [900, 1000],
          "size_min": [500, 300, 500], "size_max": [800, 400, 800], "grid": [16, 24], "seed": 5, "wind": [1, 0, -2],
          "overlap": 0.5, "warm_up": [3, 4], "simulations": 4, "random_orientation": true,
          "cloud": {"steps_per_second": 5, "albedo": 0.9, "quarter_turns": 3, "mirrored": true}})",
      "scene.json: cloud_field", "", field);
  ASSERT_TRUE(error.ok()) << error.message();
  EXPECT_EQ(field.count, 12u);
  EXPECT_EQ(field.areaCenterZ, -200.0f);
  EXPECT_EQ(field.areaSizeX, 5000.0f);
  EXPECT_EQ(field.altitudeMax, 1000.0f);
  EXPECT_EQ(field.sizeMax.y, 400.0f);
  EXPECT_EQ(field.gridMin, 16u);
  EXPECT_EQ(field.seed, 5u);
  EXPECT_EQ(field.wind.z, -2.0f);
  EXPECT_EQ(field.overlap, 0.5f);
  EXPECT_EQ(field.warmUpMax, 4u);
  EXPECT_EQ(field.simulations, 4u);
  EXPECT_TRUE(field.randomOrientation);
  EXPECT_EQ(field.cloud.placement.quarterTurns, 3u);
  EXPECT_TRUE(field.cloud.placement.mirrored);
  EXPECT_EQ(field.cloud.simulation.stepsPerSecond, 5.0);
  EXPECT_EQ(field.cloud.optics.albedo, 0.9);

  const vkclouds::Error typo = vkclouds::parseFieldJson(R"({"cuont": 3})", "scene.json: cloud_field", "", field);
  EXPECT_NE(typo.what.find("cuont"), std::string::npos) << typo.message();
  const vkclouds::Error reversed = vkclouds::parseFieldJson(R"({"grid": [30, 20]})", "f", "", field);
  EXPECT_NE(reversed.what.find("lowest, highest"), std::string::npos) << reversed.message();
  const vkclouds::Error turns = vkclouds::parseFieldJson(R"({"cloud": {"quarter_turns": 4}})", "f", "", field);
  EXPECT_NE(turns.what.find("quarter_turns"), std::string::npos) << turns.message();
  const vkclouds::Error shortArea = vkclouds::parseFieldJson(R"({"area": {"size": [3]}})", "f", "", field);
  EXPECT_NE(shortArea.what.find("[x, z]"), std::string::npos) << shortArea.message();
}

TEST(QualityJson, ReadsTheLargeSceneKnobsAndRefusesOutOfRange) {
  vkclouds::Quality q;
  const vkclouds::Error error = vkclouds::parseQualityJson(
      R"({"max_distance": 5000, "update_budget_ms": 1.5, "catch_up_steps": 3, "lod_pixels_per_cell": 4,
          "lod_minimum": 0.5, "shadow_map_size": 256, "shadow_distance": 9000, "inter_cloud_shadows": false})",
      "scene.json: cloud_quality", q);
  ASSERT_TRUE(error.ok()) << error.message();
  EXPECT_EQ(q.maxDistance, 5000.0);
  EXPECT_EQ(q.updateBudgetMs, 1.5);
  EXPECT_EQ(q.catchUpSteps, 3u);
  EXPECT_EQ(q.lodPixelsPerCell, 4.0);
  EXPECT_EQ(q.lodMinimum, 0.5);
  EXPECT_EQ(q.shadowMapSize, 256u);
  EXPECT_EQ(q.shadowDistance, 9000.0);
  EXPECT_FALSE(q.interCloudShadows);
  for (const char* bad : {R"({"shadow_map_size": 8})", R"({"lod_minimum": 0})", R"({"update_budget_ms": -1})"}) {
    const vkclouds::Error refused = vkclouds::parseQualityJson(bad, "q", q);
    EXPECT_EQ(refused.code, vkclouds::ErrorCode::InvalidArgument) << bad;
    EXPECT_NE(refused.what.find("out of range"), std::string::npos) << refused.message();
  }
}

}  // namespace
