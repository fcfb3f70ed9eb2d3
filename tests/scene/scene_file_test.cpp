// Scene files: values, defaults, and clear errors for bad ones.
#include <gtest/gtest.h>

#include "engine/core/input_error.h"
#include "engine/scene/json_object.h"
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

TEST(SceneFile, WrittenScenesReadBackToTheSameValues) {
  const SceneFile scene = parse(R"({
    "camera": {"position": [1.5, 2, -3], "yaw": 10.25, "pitch": -5, "fov": 45},
    "sun": {"azimuth": 91, "elevation": 12.5, "intensity": 2, "color": [1, 0.5, 0.25]},
    "sky": {"zenith": [0.1, 0.2, 0.3], "horizon": [0.6, 0.7, 0.8], "fog_density": 0.001, "fog_height_falloff": 0.002},
    "terrain": "land/hills.glb", "terrain_detail": 2.5})");
  const nlohmann::json written = sceneJson(scene, "/scenes");
  EXPECT_EQ(written["terrain"], "land/hills.glb") << "below the saved file's folder: relative";
  const SceneFile back = parse(written.dump());
  EXPECT_EQ(sceneJson(back, "/scenes"), written);
  EXPECT_EQ(back.camera.position, scene.camera.position);
  EXPECT_EQ(back.environment.skyHorizon, glm::vec3(0.6f, 0.7f, 0.8f));
  EXPECT_FLOAT_EQ(back.environment.fogHeightFalloff, 0.002f);
  EXPECT_EQ(back.terrain, scene.terrain);
  EXPECT_EQ(sceneJson(scene, "/elsewhere")["terrain"], "/scenes/land/hills.glb") << "outside it: absolute";
  EXPECT_FALSE(sceneJson(parse("{}"), "/scenes").contains("terrain_detail"));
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

TEST(Json, DuplicateKeysDeepNestingAndHugeNumbersAreInputErrors) {
  EXPECT_NO_THROW(parseJson(R"({"a": {"b": 1}, "c": {"b": 2}})", "t.json")) << "one key in two objects";
  testing_support::expectThrowContaining<InputError>([] { parseJson(R"({"a": 1, "b": {"c": 2, "c": 3}})", "t.json"); },
                                                     "t.json: key 'c' appears twice in one object");
  const std::string deep = std::string(64, '[') + std::string(64, ']'), deeper = "[" + deep + "]";
  EXPECT_NO_THROW(parseJson(deep, "t.json")) << "64 levels";
  testing_support::expectThrowContaining<InputError>([&] { parseJson(deeper, "t.json"); }, "nested deeper than 64 levels");
  testing_support::expectThrowContaining<InputError>([] { parseJson(R"({"x": 1e400})", "t.json"); }, "number overflow");
}

// A control character in a key or a string (\u0000 had cut the message short at the NUL and reached stderr raw)
// is refused, quoted escaped; printable text, accents included, is not.
TEST(Json, ControlCharactersInKeysAndStringsAreRefusedAndQuotedEscaped) {
  testing_support::expectThrowContaining<InputError>([] { parseJson(R"({"a\u0000b": 1})", "t.json"); },
                                                     "t.json: the key 'a\\u0000b' holds a control character");
  testing_support::expectThrowContaining<InputError>([] { parseJson(R"({"file": "x\u001b[2J.npy"})", "t.json"); },
                                                     "the string 'x\\u001b[2J.npy' holds a control character");
  testing_support::expectThrowContaining<InputError>([] { parseJson(R"(["tab\there"])", "t.json"); }, "'tab\\u0009here'");
  EXPECT_NO_THROW(parseJson(R"({"name": "Föhn wall \u00e9"})", "t.json"));
}

TEST(Json, WholeNumbersAndFloatBoundsAreReadAsStored) {
  const nlohmann::json doc = parseJson(R"({"seed": 4294967295, "half": 5.5, "whole": 7.0, "minus": -1,
                                          "tiny": [0.001, 0.001, 0.001]})", "t.json");
  const JsonObject o(doc, "t.json");
  EXPECT_EQ(o.unsignedInteger("seed", 0), 4294967295u);
  EXPECT_EQ(o.unsignedInteger("whole", 0), 7u);
  testing_support::expectThrowContaining<InputError>([&] { o.unsignedInteger("half", 0); }, "expected a whole number");
  testing_support::expectThrowContaining<InputError>([&] { o.unsignedInteger("minus", 0); }, "expected a whole number");
  EXPECT_EQ(o.vec3("tiny", glm::vec3(1.0f), 1e-3f, 1e6f).x, 1e-3f) << "0.001 is inside [0.001f, 1e6]";
}

}  // namespace
}  // namespace engine
