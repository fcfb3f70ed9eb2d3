// The tiny clouds' copies (Quality::tinyCloudPixels): when more clouds fall
// behind at once than a frame's copies can catch up with, as the instances
// of a stepping simulation do at its every step, the ones left wait drawn
// from the copy they have, not one by one.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/api/api_scene_fixture.h"

namespace api_test {
namespace {

TEST_F(ApiSceneTest, InstancesOfASteppingSimulationStayTinyThroughItsSteps) {
  makeContext(vkclouds::Quality{});
  constexpr int kColumns = 8, kRows = 6;  // 48 clouds a few pixels across: more than a frame's 32 copies
  auto placed = [](int k) {
    vkclouds::Placement p = cloudAt(-1050.0f + 300.0f * static_cast<float>(k % kColumns), 3000.0f).placement;
    p.center.y = 1000.0f + 150.0f * static_cast<float>(k / kColumns);
    p.size = {200.0f, 150.0f, 200.0f};
    return p;
  };
  vkclouds::CloudDesc source = cloudAt(0.0f, 3000.0f);
  source.placement = placed(0);
  const vkclouds::CloudId first = add(source);
  for (int k = 1; k < kColumns * kRows; ++k) {
    vkclouds::CloudId id;
    ASSERT_TRUE(clouds_->addInstance(first, placed(k), id).ok());
  }
  uint32_t fewest = kColumns * kRows, steps = 0;
  for (int f = 0; f < 60; ++f) {
    const vkclouds::FrameStats stats = frame(f / 60.0);
    ASSERT_EQ(stats.culled, 0u);
    steps += stats.caSteps;
    if (f >= 2) fewest = std::min(fewest, stats.tinyClouds);  // two frames to copy them all first
  }
  EXPECT_GE(steps, 9u) << "the simulation stepped at its 10 a second";
  EXPECT_EQ(fewest, static_cast<uint32_t>(kColumns * kRows))
      << "at a step all 48 copies fall behind: 32 are made again that frame, the other 16 drawn from theirs meanwhile";
}

}  // namespace
}  // namespace api_test
