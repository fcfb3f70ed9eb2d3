#include "samples/sky_scene/pass_history.h"

#include <gtest/gtest.h>

namespace {

using engine::ScopeTime;

TEST(PassHistory, APassThatRunsOnSomeFramesKeepsItsRowAndShowsItsMeanCost) {
  sky_scene::PassHistory history(4);
  history.add({ScopeTime{"terrain", 2.0}, ScopeTime{"light sweep", 4.0}});
  history.add({ScopeTime{"terrain", 2.0}});
  history.add({ScopeTime{"terrain", 4.0}, ScopeTime{"ca step", 1.0}});
  const std::vector<sky_scene::PassMean> means = history.means();
  ASSERT_EQ(means.size(), 3u);
  EXPECT_EQ(means[0].name, "terrain");
  EXPECT_DOUBLE_EQ(means[0].meanMs, 8.0 / 3.0);
  EXPECT_EQ(means[1].name, "light sweep");
  EXPECT_DOUBLE_EQ(means[1].meanMs, 4.0 / 3.0);  // once in three frames
  EXPECT_EQ(means[2].name, "ca step");
  EXPECT_DOUBLE_EQ(means[2].meanMs, 1.0);  // seen in one frame so far: the mean of that one
}

TEST(PassHistory, OnlyTheLastFramesOfTheWindowCount) {
  sky_scene::PassHistory history(2);
  history.add({ScopeTime{"march", 10.0}});
  history.add({ScopeTime{"march", 2.0}});
  history.add({ScopeTime{"march", 4.0}});
  EXPECT_DOUBLE_EQ(history.means().at(0).meanMs, 3.0);
  history.add({});
  history.add({});
  EXPECT_DOUBLE_EQ(history.means().at(0).meanMs, 0.0) << "a pass that stopped running falls to zero";
}

TEST(PassHistory, ANameTimedTwiceInAFrameIsSummed) {
  sky_scene::PassHistory history(8);
  history.add({ScopeTime{"light sweep", 1.5}, ScopeTime{"light sweep", 2.5}});
  ASSERT_EQ(history.means().size(), 1u);
  EXPECT_DOUBLE_EQ(history.means()[0].meanMs, 4.0);
}

}  // namespace
