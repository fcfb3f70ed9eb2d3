// Tier 3: the sky scene rendered headless on lavapipe against golden images.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/platform/headless_target.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_renderer.h"
#include "tests/support/golden_image.h"
#include "tests/support/gpu_test.h"

namespace engine {
namespace {

class SkyImageTest : public testing::GpuTest {
 protected:
  Rgba8Image render(const sky_scene::SceneSettings& settings, VkExtent2D extent, uint32_t frames = 1,
                    double frameSeconds = 1.0 / 60.0) {
    HeadlessTarget target(context(), extent);
    sky_scene::SkyRenderer renderer(context(), settings, target.format());
    FrameRecorder recorder(context());
    for (uint32_t frame = 0; frame < frames; ++frame)
      renderer.drawFrame(recorder, target, settings.camera, frame * frameSeconds);
    recorder.finish();
    return target.pixels();
  }
};

sky_scene::SceneSettings terrainScene() {
  sky_scene::SceneSettings settings;
  settings.terrain = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "bin" / "terrain.glb";
  return settings;
}

TEST_F(SkyImageTest, TerrainUnderTheSky) {
  const Rgba8Image image = render(terrainScene(), {160, 90});
  const std::string problem = testing::checkGolden("sky_terrain", image);
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST_F(SkyImageTest, LowSunFromTheSideWithoutTerrain) {
  sky_scene::SceneSettings settings;
  settings.environment.sunElevationDegrees = 3.0f;
  settings.environment.sunAzimuthDegrees = -30.0f;
  settings.camera.pitchDegrees = 2.0f;
  const std::string problem = testing::checkGolden("sky_low_sun", render(settings, {160, 90}));
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST_F(SkyImageTest, SameInputSameImage) {
  const Rgba8Image first = render(terrainScene(), {64, 48});
  const Rgba8Image second = render(terrainScene(), {64, 48}, 2);
  EXPECT_EQ(first.pixels, second.pixels);
}

sky_scene::SceneSettings cloudScene(const std::string& quality) {
  sky_scene::SceneSettings settings = terrainScene();
  settings.clouds = {sky_scene::defaultCloud()};
  settings.quality = clouds::CloudQuality::preset(quality);
  return settings;
}

// The first frame, as sky_scene opens: the default cloud's warm-up has formed it.
TEST_F(SkyImageTest, CloudOverTheTerrain) {
  const std::string problem = testing::checkGolden("cloud_over_terrain", render(cloudScene("medium"), {160, 90}, 1, 0.1));
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST_F(SkyImageTest, CloudAtFullResolutionTowardsTheSun) {
  sky_scene::SceneSettings settings = cloudScene("high");
  settings.environment.sunAzimuthDegrees = 15.0f;
  settings.environment.sunElevationDegrees = 20.0f;
  const std::string problem = testing::checkGolden("cloud_towards_sun", render(settings, {160, 90}, 15, 0.1));  // frame 15: steps after the warm-up, blended
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST_F(SkyImageTest, SameSeedSameCloudImageBitForBit) {
  const Rgba8Image first = render(cloudScene("medium"), {96, 54}, 12, 0.1);
  const Rgba8Image second = render(cloudScene("medium"), {96, 54}, 12, 0.1);
  EXPECT_EQ(first.pixels, second.pixels);
  sky_scene::SceneSettings otherSeed = cloudScene("medium");
  otherSeed.clouds[0].simulation.ca.seed = 2;
  EXPECT_NE(render(otherSeed, {96, 54}, 12, 0.1).pixels, first.pixels) << "the seed must matter";
}

TEST(GoldenComparison, MeasuresDifferences) {
  Rgba8Image a{2, 1, {10, 10, 10, 255, 200, 200, 200, 255}};
  Rgba8Image b{2, 1, {10, 10, 10, 255, 210, 200, 200, 255}};
  const testing::ImageComparison c = testing::compareImages(a, b, 0.99);
  EXPECT_DOUBLE_EQ(c.meanDifference, 10.0 / 6.0);
  EXPECT_EQ(c.maxDifference, 10);
  EXPECT_EQ(c.diff.pixels[4], 40);
  EXPECT_THROW(testing::compareImages(a, Rgba8Image{1, 1, {0, 0, 0, 0}}, 0.99), std::invalid_argument);
}

}  // namespace
}  // namespace engine
