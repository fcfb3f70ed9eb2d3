// The frame benches' statistics (tools/cloud_bench/frame_statistics.h).
#include "tools/cloud_bench/frame_statistics.h"

#include <gtest/gtest.h>

namespace bench {
namespace {

TEST(FrameStatistics, TheMedianIsTheMiddleValueOrTheUpperOfTwo) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 3.0);
}

TEST(FrameStatistics, TheCloudsWorstFrameLeavesOutTheHostsSpikes) {
  // Frame 2's host passes spike (the machine), frame 3's clouds (a step and a light update on one frame).
  const std::vector<FrameTime> frames = {{10.0, 2.0}, {20.0, 2.0}, {13.0, 5.0}, {10.0, 2.0}};
  // The host's passes: 8, 18, 8, 8, median 8; the clouds' slowest frame 5.
  EXPECT_DOUBLE_EQ(cloudsWorstMs(frames), 13.0);
  EXPECT_EQ(cloudsWorstMs({}), 0.0);
}

}  // namespace
}  // namespace bench
