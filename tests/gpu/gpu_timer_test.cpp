// GPU timestamps: a frame with more scopes than the timer holds is reported
// as untimed, and the next frame has room for all of them.
#include <gtest/gtest.h>

#include "engine/gpu/context.h"
#include "engine/gpu/gpu_timer.h"
#include "tests/support/gpu_test.h"

namespace engine {
namespace {

using testing::GpuTest;

void recordScopes(GpuContext& context, GpuTimer& timer, int count) {
  context.submitAndWait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    for (int i = 0; i < count; ++i) timer.end(cmd, timer.begin(cmd, "scope " + std::to_string(i)));
  });
}

TEST_F(GpuTest, ATimerGrowsToFitAFrameThatOverflowedIt) {
  GpuTimer timer(context(), 2);
  ASSERT_TRUE(timer.supported()) << "lavapipe has timestamps";
  recordScopes(context(), timer, 5);
  EXPECT_EQ(timer.collect().size(), 2u);
  EXPECT_EQ(timer.untimed(), 3u) << "the overflow is counted, not silent";
  recordScopes(context(), timer, 5);
  const std::vector<ScopeTime> times = timer.collect();
  ASSERT_EQ(times.size(), 5u);
  EXPECT_EQ(timer.untimed(), 0u);
  EXPECT_EQ(times[4].name, "scope 4");
  for (const ScopeTime& t : times) EXPECT_GE(t.milliseconds, 0.0);
}

}  // namespace
}  // namespace engine
