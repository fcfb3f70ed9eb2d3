// Scene files: values, defaults, and clear errors for bad ones.
#include <gtest/gtest.h>

#include "engine/core/input_error.h"
#include "engine/scene/scene_file.h"
#include "tests/support/expect_throw.h"

namespace engine {
namespace {

SceneFile parse(const std::string& text) { return parseScene(nlohmann::json::parse(text), "scene.json", "/scenes", {"clouds"}); }

void expectError(const std::string& text, const std::string& fragment) {
  testing_support::expectThrowContaining<InputError>([&] { parse(text); }, fragment);
}

TEST(SceneFile, ReadsCameraSunSkyAndTerrain) {
  const SceneFile scene = parse(R"({
    "camera": {"position": [1, 2, 3], "yaw": 10, "pitch": -5, "fov": 45},
    "sun": {"azimuth": 90, "elevation": 12, "intensity": 2, "color": [1, 0.5, 0.25]},
    "sky": {"zenith": [0.1, 0.2, 0.3], "fog_density": 0.001},
    "terrain": "hills.glb", "terrain_detail": 2.5,
    "clouds": []})");
  EXPECT_EQ(scene.camera.position, glm::vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(scene.camera.yawDegrees, 10.0f);
  EXPECT_FLOAT_EQ(scene.camera.fovYDegrees, 45.0f);
  EXPECT_FLOAT_EQ(scene.environment.sunElevationDegrees, 12.0f);
  EXPECT_EQ(scene.environment.sunColor, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(scene.environment.fogDensity, 0.001f);
  EXPECT_EQ(scene.environment.skyHorizon, Environment{}.skyHorizon);  // default kept
  EXPECT_EQ(scene.terrain, std::filesystem::path("/scenes/hills.glb"));
  EXPECT_EQ(scene.terrainDetail, 2.5f);
  EXPECT_FALSE(parse("{}").terrainDetail.has_value());
  EXPECT_TRUE(scene.document.contains("clouds"));
}

TEST(SceneFile, SunDirectionFollowsAzimuthAndElevation) {
  const SceneFile scene = parse(R"({"sun": {"azimuth": 90, "elevation": 0}})");
  const glm::vec3 d = scene.environment.sunDirection();
  EXPECT_NEAR(d.x, 1.0f, 1e-6f);
  EXPECT_NEAR(d.y, 0.0f, 1e-6f);
  EXPECT_NEAR(parse(R"({"sun": {"elevation": 90}})").environment.sunDirection().y, 1.0f, 1e-6f);
}

TEST(SceneFile, Errors) {
  expectError(R"({"camra": {}})", "unknown key 'camra'");
  expectError(R"({"camera": {"fov": 500}})", "scene.json.camera.fov: 500 is out of range");
  expectError(R"({"camera": {"fov": "wide"}})", "expected a number");
  expectError(R"({"camera": {"position": [1, 2]}})", "array of 3 numbers");
  expectError(R"({"camera": {"zoom": 2}})", "unknown key 'zoom'");
  expectError(R"({"sun": {"elevation": -91}})", "sun.elevation");
  expectError(R"({"sun": 5})", "expected a JSON object");
  expectError(R"({"terrain": 3})", "expected a string");
  expectError(R"({"terrain_detail": 0})", "terrain_detail: 0 is out of range");
}

}  // namespace
}  // namespace engine
