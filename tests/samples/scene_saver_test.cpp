// sky_scene's scene files without a GPU: a saved scene (simulated, static and
// instanced clouds, the quality, exposure and shadows) loads back to the same
// settings and saves again to the same text; instances are checked by name;
// the panel's sun follows a day's path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/core/input_error.h"
#include "samples/sky_scene/scene_editor.h"
#include "samples/sky_scene/scene_loader.h"
#include "samples/sky_scene/scene_saver.h"
#include "tests/support/expect_throw.h"

namespace {

const std::filesystem::path kDir = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "tests" / "scene_saver";

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path writeText(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(kDir);
  std::ofstream(kDir / name) << text;
  return kDir / name;
}

// Two simulations, a static density and instances of both, every engine setting off its default.
sky_scene::SceneSettings editedScene() {
  sky_scene::SceneSettings scene;
  scene.camera.position = {10.0f, 320.5f, 1800.0f};
  scene.camera.yawDegrees = -12.5f;
  scene.environment.sunAzimuthDegrees = 250.0f;
  scene.environment.sunElevationDegrees = 14.0f;
  scene.environment.fogDensity = 2e-5f;
  scene.tonemap.exposure = 2.25f;
  scene.terrain = "/opt/terrain/hills.glb";
  scene.terrainDetail = 1.5f;
  scene.cloudShadows = false;
  vkclouds::CloudDesc simulated;
  simulated.simulation.gridX = simulated.simulation.gridY = simulated.simulation.gridZ = 16;
  simulated.simulation.seed = 9;
  simulated.simulation.extinction = 0.05;
  simulated.simulation.warmUpSteps = 12;
  simulated.placement.velocity = {4.0f, 0.0f, 0.0f};
  vkclouds::CloudDesc still;
  still.isStatic = true;
  still.staticDensity = {2, 2, 2, {0.0f, 0.125f, 0.25f, 0.375f, 0.5f, 0.625f, 0.75f, 1.0f}};
  still.placement.center = {-900.0f, 1500.0f, -2000.0f};
  vkclouds::CloudDesc instance = simulated;
  instance.placement.center = {1200.0f, 1400.0f, -1500.0f};
  instance.placement.quarterTurns = 1;
  instance.optics.albedo = 0.8;
  vkclouds::CloudDesc stillInstance = still;
  stillInstance.placement.mirrored = true;
  scene.clouds = {simulated, still, instance, stillInstance, instance};
  scene.densityOf = {0, 1, 0, 1, 0};
  scene.quality = vkclouds::qualityPreset(vkclouds::QualityPreset::Low);
  scene.quality.maxSteps = 200;
  return scene;
}

TEST(SceneSaver, ASavedSceneLoadsBackToTheSameSettingsAndText) {
  const sky_scene::SceneSettings scene = editedScene();
  std::filesystem::create_directories(kDir / "first");
  std::filesystem::create_directories(kDir / "again");
  sky_scene::saveSceneFile(kDir / "first" / "scene.json", scene);
  sky_scene::SceneSettings loaded;
  sky_scene::applySceneFile(kDir / "first" / "scene.json", loaded);
  sky_scene::saveSceneFile(kDir / "again" / "scene.json", loaded);
  EXPECT_EQ(readText(kDir / "again" / "scene.json"), readText(kDir / "first" / "scene.json"));

  EXPECT_EQ(loaded.densityOf, scene.densityOf);
  EXPECT_EQ(loaded.clouds[1].staticDensity.values, scene.clouds[1].staticDensity.values);
  EXPECT_TRUE(std::filesystem::exists(kDir / "first" / "scene.cloud1.npy")) << "the static density beside the scene";
  EXPECT_FALSE(std::filesystem::exists(kDir / "first" / "scene.cloud3.npy")) << "an instance saves no density";
  EXPECT_TRUE(loaded.clouds[3].isStatic);
  EXPECT_TRUE(loaded.clouds[3].placement.mirrored);
  EXPECT_DOUBLE_EQ(loaded.clouds[2].optics.albedo, 0.8) << "an instance keeps its own optics";
  EXPECT_EQ(loaded.clouds[4].simulation.seed, 9u) << "and shows its source's simulation";
  EXPECT_FLOAT_EQ(loaded.tonemap.exposure, 2.25f);
  EXPECT_FALSE(loaded.cloudShadows);
  EXPECT_EQ(loaded.terrain, scene.terrain);
  EXPECT_FLOAT_EQ(loaded.camera.yawDegrees, -12.5f);
  EXPECT_EQ(vkclouds::describe(loaded.quality), vkclouds::describe(scene.quality));
}

TEST(SceneSaver, AnUnwritablePlaceIsNamed) {
  const std::filesystem::path missing = kDir / "no such folder" / "scene.json";
  testing_support::expectThrowContaining<engine::InputError>([&] { sky_scene::saveSceneFile(missing, editedScene()); },
                                                             "no such folder");
}

TEST(SceneLoader, AnInstanceNamesAnEarlierCloudAndTakesNoDensityKeys) {
  auto expectError = [](const std::string& clouds, const std::string& fragment) {
    const std::filesystem::path file = writeText("instances.json", R"({"clouds": )" + clouds + "}");
    sky_scene::SceneSettings scene;
    testing_support::expectThrowContaining<engine::InputError>([&] { sky_scene::applySceneFile(file, scene); }, fragment);
  };
  expectError(R"([{"instance_of": 0}])", "the first cloud has no earlier cloud to show");
  expectError(R"([{}, {"instance_of": 1}])", "clouds[1].instance_of: 1 is out of range");
  expectError(R"([{}, {"instance_of": 0, "seed": 4}])", "clouds[1].seed: does not apply to an instance");
  expectError(R"([{}, {"instance_of": 0, "density_file": "d.npy"}])", "does not apply to an instance");

  sky_scene::SceneSettings scene;
  sky_scene::applySceneFile(writeText("chain.json", R"({"clouds": [{"seed": 5}, {"instance_of": 0, "position": [0, 900, 0]},
                                                                    {"instance_of": 1}]})"),
                            scene);
  EXPECT_EQ(scene.densityOf, (std::vector<uint32_t>{0, 0, 0})) << "an instance of an instance shows the first's density";
  EXPECT_EQ(scene.clouds[2].simulation.seed, 5u);
  EXPECT_FLOAT_EQ(scene.clouds[1].placement.center.y, 900.0f);
}

TEST(SceneLoader, ExposureAndCloudShadowsAreSceneKeys) {
  sky_scene::SceneSettings scene;
  sky_scene::applySceneFile(writeText("tonemap.json", R"({"tonemap": {"exposure": 3}, "cloud_shadows": false})"), scene);
  EXPECT_FLOAT_EQ(scene.tonemap.exposure, 3.0f);
  EXPECT_FALSE(scene.cloudShadows);
  testing_support::expectThrowContaining<engine::InputError>(
      [&] { sky_scene::applySceneFile(writeText("bad_tonemap.json", R"({"tonemap": {"gamma": 2}})"), scene); },
      "unknown key 'gamma'");
  testing_support::expectThrowContaining<engine::InputError>(
      [&] { sky_scene::applySceneFile(writeText("bad_exposure.json", R"({"tonemap": {"exposure": 0}})"), scene); },
      "tonemap.exposure: 0 is out of range");
}

TEST(SunPath, RisesInTheEastStandsSouthAtNoonAndSetsInTheWest) {
  const sky_scene::SunAngles dawn = sky_scene::sunAtHour(6.0), noon = sky_scene::sunAtHour(12.0, 55.0f);
  const sky_scene::SunAngles dusk = sky_scene::sunAtHour(18.0), night = sky_scene::sunAtHour(0.0);
  EXPECT_FLOAT_EQ(dawn.azimuthDegrees, 90.0f);
  EXPECT_NEAR(dawn.elevationDegrees, 0.0f, 1e-4f);
  EXPECT_FLOAT_EQ(noon.azimuthDegrees, 180.0f);
  EXPECT_FLOAT_EQ(noon.elevationDegrees, 55.0f);
  EXPECT_FLOAT_EQ(dusk.azimuthDegrees, 270.0f);
  EXPECT_NEAR(dusk.elevationDegrees, 0.0f, 1e-4f);
  EXPECT_LT(night.elevationDegrees, -50.0f);
  EXPECT_FLOAT_EQ(sky_scene::sunAtHour(27.0).azimuthDegrees, sky_scene::sunAtHour(3.0).azimuthDegrees) << "a day repeats";
}

}  // namespace
