// The render scale frame by frame (CloudQuality::fullResolutionPixels): full
// resolution for clouds small on screen, half above the budget, and back to
// full only at half the budget.
#include <gtest/gtest.h>

#include "modules/clouds/render/cloud_render_scale.h"

namespace {

clouds::CloudQuality withBudget(double pixels) {
  clouds::CloudQuality quality;  // medium: render scale 0.5
  quality.fullResolutionPixels = pixels;
  return quality;
}

TEST(RenderScaleChoice, CloudsWithinTheBudgetAreMarchedAtFullResolution) {
  clouds::RenderScaleChoice choice;
  EXPECT_EQ(choice.thisFrame(withBudget(1000.0), 1000), 1.0);
  clouds::RenderScaleChoice other;
  EXPECT_EQ(other.thisFrame(withBudget(1000.0), 1001), 0.5);
}

TEST(RenderScaleChoice, BackToFullResolutionOnlyAtHalfTheBudget) {
  clouds::RenderScaleChoice choice;
  const clouds::CloudQuality quality = withBudget(1000.0);
  EXPECT_EQ(choice.thisFrame(quality, 900), 1.0);
  EXPECT_EQ(choice.thisFrame(quality, 1100), 0.5);  // over the budget: half
  EXPECT_EQ(choice.thisFrame(quality, 900), 0.5);   // within it again, above half of it: still half
  EXPECT_EQ(choice.thisFrame(quality, 501), 0.5);
  EXPECT_EQ(choice.thisFrame(quality, 500), 1.0);
  EXPECT_EQ(choice.thisFrame(quality, 999), 1.0);   // full stays full up to the budget
}

TEST(RenderScaleChoice, NoBudgetOrFullResolutionKeepTheRenderScale) {
  clouds::RenderScaleChoice choice;
  EXPECT_EQ(choice.thisFrame(withBudget(0.0), 1), 0.5);
  clouds::CloudQuality full = withBudget(1000.0);
  full.renderScale = 1.0;
  EXPECT_EQ(choice.thisFrame(full, 1u << 30), 1.0);
  // Leaving the budget off forgets the last choice: a budget again decides afresh.
  EXPECT_EQ(choice.thisFrame(withBudget(1000.0), 1100), 0.5);
  EXPECT_EQ(choice.thisFrame(withBudget(0.0), 10), 0.5);
  EXPECT_EQ(choice.thisFrame(withBudget(1000.0), 900), 1.0);
}

TEST(RenderScaleChoice, ThePresetsBudget) {
  EXPECT_GT(clouds::CloudQuality::preset("medium").fullResolutionPixels, 0.0);
  EXPECT_EQ(clouds::CloudQuality::preset("low").fullResolutionPixels, 0.0);
  clouds::CloudQuality bad = withBudget(-1.0);
  EXPECT_THROW(bad.validate(), std::exception);
}

}  // namespace
