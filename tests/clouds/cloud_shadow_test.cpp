// The clouds' shadow map through the public API: every texel is the light the
// CPU reference's light volume holds where that texel's ray towards the sun
// leaves the cloud's box (1 where it meets no cloud), and the shadow moves with
// the cloud.
#include "tests/clouds/cloud_shadow_fixture.h"

namespace clouds::testing {
namespace {

TEST_F(CloudShadowTest, EachTexelIsTheCpuLightLeavingTheCloudTowardsTheGround) {
  vkclouds::CloudId id;
  const vkclouds::CloudDesc cloud = staticBlob();
  ASSERT_TRUE(clouds_->addCloud(cloud, id).ok());
  vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));
  view.sunDirection = {static_cast<float>(sun.x), static_cast<float>(sun.y), static_cast<float>(sun.z)};  // unit
  const Shadow shadow = frame(0.0, view);

  const auto [worst, darkest, shadowed] = compareWithCpu(shadow, cpuLight(cloud, sun), sun);  // the same density, sun and optics
  std::printf("shadow map %u^2: %d texels under the cloud, darkest %.3f, worst difference from the CPU light %.4f\n",
              shadow.size, shadowed, darkest, worst);
  EXPECT_GT(shadowed, 100) << "the cloud's shadow covers part of the map";
  EXPECT_LT(darkest, 0.8) << "and darkens it";
  EXPECT_LT(worst, 0.01) << "within 0.01 of the CPU reference everywhere (1 where no cloud is)";
}

// A cloud a few pixels across on screen casts its shadow from the tiny clouds' atlas (Quality::tinyCloudPixels; one
// draw for all such clouds): still the CPU light where each texel's ray leaves its box, within the copy's resampling.
TEST_F(CloudShadowTest, ATinyCloudCastsItsShadowFromItsCoarseCopy) {
  vkclouds::Quality quality = clouds_->quality();
  quality.tinyCloudPixels = 64.0;  // the whole 64x40 view but its width
  ASSERT_TRUE(clouds_->setQuality(quality).ok());
  vkclouds::CloudDesc cloud = staticBlob();
  cloud.placement.center.z = -2800.0f;
  cloud.placement.size = {500.0f, 400.0f, 500.0f};
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds_->addCloud(cloud, id).ok());
  vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));
  view.sunDirection = {static_cast<float>(sun.x), static_cast<float>(sun.y), static_cast<float>(sun.z)};
  frame(0.0, view);  // the shadow map knows the view's pixels from the first record() on
  const Shadow shadow = frame(0.0, view);
  EXPECT_EQ(clouds_->lastFrameStats().tinyClouds, 1u) << "drawn from its copy";
  const auto [worst, darkest, shadowed] = compareWithCpu(shadow, cpuLight(cloud, sun), sun);
  std::printf("tiny cloud's shadow: %d texels under it, darkest %.3f, worst difference from the CPU light %.4f\n", shadowed,
              darkest, worst);
  EXPECT_GT(shadowed, 20) << "its shadow covers part of the map";
  EXPECT_LT(darkest, 0.8) << "and darkens it";
  EXPECT_LT(worst, 0.015) << "the copy holds the light texel for texel (in half floats): measured 0.0083";
}

// A cloud that was never in view has no light of its own yet: it is lit once, so that its shadow is there the
// first frame (on the ground the camera sees, or on the clouds in view), and not again while out of view.
TEST_F(CloudShadowTest, ACloudNeverInViewCastsItsShadowFromTheFirstFrame) {
  vkclouds::CloudId id;
  const vkclouds::CloudDesc cloud = staticBlob();  // north of the camera
  ASSERT_TRUE(clouds_->addCloud(cloud, id).ok());
  vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed, {0.0f, 0.1f, 1.0f});  // looking south
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));
  view.sunDirection = {static_cast<float>(sun.x), static_cast<float>(sun.y), static_cast<float>(sun.z)};
  const Shadow shadow = frame(0.0, view);
  vkclouds::CloudStatus status;
  ASSERT_TRUE(clouds_->cloudStatus(id, status).ok());
  EXPECT_TRUE(status.culled);
  const auto [worst, darkest, shadowed] = compareWithCpu(shadow, cpuLight(cloud, sun), sun);
  EXPECT_GT(shadowed, 100) << "its shadow is in the map though the cloud is out of view";
  EXPECT_LT(worst, 0.01) << "the shadow of its light as the CPU computes it";
  for (int f = 1; f <= 5; ++f) frame(0.1 * f, view);
  ASSERT_TRUE(clouds_->cloudStatus(id, status).ok());
  EXPECT_EQ(status.lightUpdates, 1u) << "lit once; not again while out of view";
}

TEST_F(CloudShadowTest, TheShadowMovesWithTheCloud) {
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds_->addCloud(staticBlob(), id).ok());
  const vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  auto centroid = [](const Shadow& s) {
    glm::dvec3 sum(0.0);  // weighted by the light the cloud takes away
    for (uint32_t j = 0; j < s.size; ++j)
      for (uint32_t i = 0; i < s.size; ++i) {
        const double w = 1.0 - s.values[j * s.size + i];
        sum += w * texelPoint(s.worldToMap, i, j, s.size);
      }
    return sum;
  };
  auto weight = [](const Shadow& s) {
    double w = 0.0;
    for (float v : s.values) w += 1.0 - v;
    return w;
  };
  const Shadow before = frame(0.0, view), after = frame(10.0, view);  // 200 m east
  const glm::dvec3 moved = centroid(after) / weight(after) - centroid(before) / weight(before);
  EXPECT_NEAR(weight(after), weight(before), 0.02 * weight(before)) << "the same shadow";
  // The map's points lie in the plane through the camera across the sun: a 200 m drift along x moves the
  // shadow by the drift's part across the sun.
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));
  const glm::dvec3 drift(200.0, 0.0, 0.0), across = drift - glm::dot(drift, sun) * sun;
  EXPECT_NEAR(moved.x, across.x, 20.0);
  EXPECT_NEAR(moved.z, across.z, 20.0);
}

// The shadow map and the clouds are two calls a frame: a light update spread over three frames takes three
// frames of the two, not two (each call had gone on with it).
TEST_F(CloudShadowTest, ASpreadLightUpdateTakesItsFramesWithShadowsAndCloudsRecordedEachFrame) {
  makeContext(true, 3);
  const vkclouds::CloudId id = add(staticBlob());
  vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  auto updates = [&] {
    vkclouds::CloudStatus status;
    EXPECT_TRUE(clouds_->cloudStatus(id, status).ok());
    return status.lightUpdates;
  };
  frame(0.0, view);
  ASSERT_EQ(updates(), 1u) << "a first light is whole at once";
  view.sunDirection = {0.6f, 0.8f, 0.0f};  // the sun moved: the spread update starts
  int frames = 0;
  for (double seconds = 1.0; updates() == 1u && frames < 10; seconds += 1.0 / 60.0, ++frames) frame(seconds, view);
  EXPECT_EQ(frames, 3);
  EXPECT_EQ(updates(), 2u);
}

// A host may draw only the shadows some frames: each recordShadows then ends the frame the last one began.
TEST_F(CloudShadowTest, ShadowsAloneStillStepTheCloudsAndFreeWhatWasRemoved) {
  vkclouds::CloudDesc cloud;
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 16;
  cloud.placement = staticBlob().placement;
  vkclouds::CloudId id, removed;
  ASSERT_TRUE(clouds_->addCloud(cloud, id).ok());
  ASSERT_TRUE(clouds_->addCloud(cloud, removed).ok());
  const vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  auto shadowsOnly = [&](double seconds) {
    EXPECT_TRUE(clouds_->update(seconds).ok());
    vkclouds::ShadowMap map;
    context().submitAndWait([&](VkCommandBuffer cmd) { EXPECT_TRUE(clouds_->recordShadows(cmd, view, map).ok()); });
  };
  shadowsOnly(0.0);
  const uint64_t withBoth = clouds_->memory().deviceBytes;
  ASSERT_TRUE(clouds_->removeCloud(removed).ok());
  for (int f = 1; f <= 30; ++f) shadowsOnly(f / 30.0);
  vkclouds::CloudStatus status;
  ASSERT_TRUE(clouds_->cloudStatus(id, status).ok());
  EXPECT_GE(status.steps, 8u) << "a second at 10 steps a second";
  EXPECT_LT(clouds_->memory().deviceBytes, withBoth) << "the removed cloud was freed";
}

}  // namespace
}  // namespace clouds::testing
