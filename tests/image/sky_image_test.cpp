// Tier 3: the sky scene rendered headless on lavapipe against golden images.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <stb/stb_image_write.h>

#include "engine/platform/headless_target.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_renderer.h"
#include "tests/scene/gltf_builder.h"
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

// A 2 x 2 PNG of one colour, as a data URI.
std::string solidPngUri(uint8_t r, uint8_t g, uint8_t b) {
  std::vector<uint8_t> texels;
  for (int i = 0; i < 4; ++i) texels.insert(texels.end(), {r, g, b, 255});
  std::vector<uint8_t> png;
  stbi_write_png_to_func([](void* out, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(out);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  }, &png, 2, 2, 4, texels.data(), 8);
  return "data:image/png;base64," + testing::base64(png);
}

// Squares 10 m ahead of a camera at the origin looking along -z, 3 m wide
// unless said: red, double-sided, facing away (left, x -6..-3) and facing the
// camera (right, x 3..6); green, single-sided, facing the camera (middle);
// grey, single-sided, facing away (above the middle one, y 2.5..4.5).
std::filesystem::path writeMaterialSquares(const std::filesystem::path& file) {
  testing::GltfBuilder gltf;
  gltf.doc()["images"] = {{{"uri", solidPngUri(255, 0, 0)}}, {{"uri", solidPngUri(0, 255, 0)}}};
  gltf.doc()["textures"] = {{{"source", 0}}, {{"source", 1}}};
  gltf.doc()["materials"] = {{{"doubleSided", true}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
                             {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}},
                             {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1.0}}}}}};
  const int uv = gltf.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2", 2);
  std::vector<int> nodes;
  auto square = [&](float x0, float y0, bool facingCamera, int material) {
    const float x1 = x0 + 3.0f, y1 = y0 + (y0 < 0.0f ? 4.0f : 2.0f);
    const int position = gltf.floats({x0, y0, -10, x1, y0, -10, x1, y1, -10, x0, y1, -10}, "VEC3", 3);
    // Counter-clockwise seen from +z (the camera) is glTF's front face.
    const std::vector<uint32_t> order = facingCamera ? std::vector<uint32_t>{0, 1, 2, 0, 2, 3} : std::vector<uint32_t>{0, 2, 1, 0, 3, 2};
    const int indices = gltf.accessor(gltf.view(order), testing::GltfBuilder::kUnsignedInt, "SCALAR", 6);
    nodes.push_back(gltf.node({{"mesh", gltf.mesh("square", {gltf.primitive({{"POSITION", position}, {"TEXCOORD_0", uv}}, indices, 4, material)})}}));
  };
  square(-6.0f, -2.0f, false, 0);
  square(3.0f, -2.0f, true, 0);
  square(-1.5f, -2.0f, true, 1);
  square(-1.5f, 2.5f, false, 2);
  gltf.scene(nodes);
  gltf.write(file);
  return file;
}

// Each material gets its own shader variant (textured or not, double-sided or not).
TEST_F(SkyImageTest, TexturesAreSampledAndOnlyDoubleSidedBackFacesAreDrawnLitFromTheirSide) {
  sky_scene::SceneSettings settings;
  settings.camera.position = glm::vec3(0.0f);
  settings.camera.pitchDegrees = 0.0f;
  settings.environment.sunAzimuthDegrees = 180.0f;  // behind the camera: it lights what faces the camera
  settings.environment.sunElevationDegrees = 30.0f;
  const sky_scene::SceneSettings skyOnly = settings;
  const std::filesystem::path dir = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(dir);
  settings.terrain = writeMaterialSquares(dir / "material_squares.gltf");
  const VkExtent2D extent{96, 54};
  const Rgba8Image squares = render(settings, extent), sky = render(skyOnly, extent);
  // x, y as fractions of the width and height from the top left. At 10 m the
  // view spans +-10.3 m across and +-5.8 m up and down.
  auto pixel = [&](const Rgba8Image& image, float x, float y) {
    const auto column = static_cast<std::size_t>(x * static_cast<float>(extent.width));
    const auto row = static_cast<std::size_t>(y * static_cast<float>(extent.height));
    const std::size_t at = (row * extent.width + column) * 4;
    return glm::ivec3(image.pixels[at], image.pixels[at + 1], image.pixels[at + 2]);
  };
  const glm::ivec3 back = pixel(squares, 0.28f, 0.5f), front = pixel(squares, 0.72f, 0.5f);
  const glm::ivec3 middle = pixel(squares, 0.5f, 0.5f), culled = pixel(squares, 0.5f, 0.2f);
  EXPECT_GT(back.r, 2 * std::max(back.g, back.b)) << "the double-sided back face shows its red texture";
  EXPECT_GT(back.r, 100);
  for (int c = 0; c < 3; ++c)  // the back face is lit as a face turned to the camera, like the front one
    EXPECT_NEAR(back[c], front[c], 2) << "channel " << c;
  EXPECT_GT(middle.g, 2 * std::max(middle.r, middle.b)) << "the front face shows its green texture";
  EXPECT_EQ(culled, pixel(sky, 0.5f, 0.2f)) << "a single-sided back face is culled: the sky shows through";
}

sky_scene::SceneSettings cloudScene(const std::string& quality) {
  sky_scene::SceneSettings settings = terrainScene();
  settings.clouds = {sky_scene::defaultCloud()};
  const vkclouds::QualityPreset preset = quality == "high" ? vkclouds::QualityPreset::High : vkclouds::QualityPreset::Medium;
  settings.quality = vkclouds::qualityPreset(preset);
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

// The terrain's sunlight passes through the cloud's shadow map: under the cloud (towards the sun, where its
// shadow falls on the near ground) the terrain is darker; nothing is brighter and the sky does not change.
TEST_F(SkyImageTest, TheCloudShadowsTheTerrainOnlyWhereItsShadowFalls) {
  sky_scene::SceneSettings settings = cloudScene("medium");
  settings.environment.sunAzimuthDegrees = 15.0f;
  settings.environment.sunElevationDegrees = 20.0f;
  const VkExtent2D extent{160, 90};
  const Rgba8Image shadowed = render(settings, extent);
  settings.cloudShadows = false;
  const Rgba8Image sunlit = render(settings, extent);
  int darker = 0, brighter = 0;
  for (std::size_t p = 0; p < std::size_t{extent.width} * extent.height; ++p) {
    int difference = 0;
    for (int c = 0; c < 3; ++c) difference += int(shadowed.pixels[p * 4 + c]) - int(sunlit.pixels[p * 4 + c]);
    darker += difference < -15;
    brighter += difference > 3;
  }
  std::printf("cloud shadow: %d of %u pixels darker, %d brighter\n", darker, extent.width * extent.height, brighter);
  EXPECT_GT(darker, 500) << "the cloud's shadow darkens a good part of the near terrain";
  EXPECT_EQ(brighter, 0);
  for (std::size_t p = 0; p < 30u * extent.width * 4; ++p)  // the top third is sky and cloud: no shadow there
    ASSERT_EQ(shadowed.pixels[p], sunlit.pixels[p]) << "byte " << p;
}

TEST_F(SkyImageTest, SameSeedSameCloudImageBitForBit) {
  const Rgba8Image first = render(cloudScene("medium"), {96, 54}, 12, 0.1);
  const Rgba8Image second = render(cloudScene("medium"), {96, 54}, 12, 0.1);
  EXPECT_EQ(first.pixels, second.pixels);
  sky_scene::SceneSettings otherSeed = cloudScene("medium");
  otherSeed.clouds[0].simulation.seed = 2;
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
