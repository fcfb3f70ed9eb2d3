// The JSON writers are the readers' inverse: a cloud or a quality with every
// knob off its default is written, read back and written again to the same
// text, and the values that matter arrive (a writer that dropped a key would
// read back as the default).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "engine/scene/npy.h"
#include "vkclouds/cloud_json.h"

namespace {

// A cloud whose every value differs from CloudDesc{}'s.
vkclouds::CloudDesc unusualCloud() {
  vkclouds::CloudDesc cloud;
  vkclouds::Simulation& s = cloud.simulation;
  s.gridX = 24;
  s.gridY = 12;
  s.gridZ = 20;
  s.rule = vkclouds::Rule::DobashiWind;
  s.extinctionDelay = 5;
  s.seed = 77;
  s.shape = {{{0.4f, 0.3f, 0.5f}, {0.3f, 0.2f, 0.35f}}, {{0.6f, 0.5f, 0.5f}, {0.2f, 0.25f, 0.2f}}};
  s.humidity = 0.2;
  s.activation = 0.004;
  s.extinction = 0.03;
  s.extinctionTopBoost = 2.5;
  s.dobashiInitialState = true;
  s.initialHumidity = 0.3;
  s.initialActivation = 0.2;
  s.wind = true;
  s.windBottom = 0.05;
  s.windTop = 0.4;
  s.windLayers = {0.0, 0.0, 0.05, 0.1, 0.1, 0.15, 0.2, 0.2, 0.25, 0.3, 0.3, 0.35};  // one a layer
  s.densityRadius = 2;
  s.floatDensity = true;
  s.stepsPerSecond = 4.5;
  s.dynamics = false;
  s.warmUpSteps = 33;
  cloud.placement = {{-120.5f, 1400.0f, -900.25f}, {900.0f, 500.0f, 700.0f}, {3.0f, 0.0f, -1.5f}, 3, true};
  cloud.optics = {0.07, 0.9, 0.4, 0.6, 0.2, 0.7, 0.25, vkclouds::ScatteringModel::Octaves, 4, 0.6, 0.4, 0.3};
  return cloud;
}

std::string written(const vkclouds::CloudDesc& cloud, const std::string& densityFile = {}) {
  std::string json;
  const vkclouds::Error error = vkclouds::writeCloudJson(cloud, densityFile, json);
  EXPECT_TRUE(error.ok()) << error.message();
  return json;
}

vkclouds::CloudDesc read(const std::string& json, const std::string& baseDirectory = ".") {
  vkclouds::CloudDesc cloud;
  const vkclouds::Error error = vkclouds::parseCloudJson(json, "round trip", baseDirectory, cloud);
  EXPECT_TRUE(error.ok()) << error.message() << "\n" << json;
  return cloud;
}

TEST(CloudJsonRoundTrip, ASimulatedCloudReadsBackToTheSameValues) {
  const std::string json = written(unusualCloud());
  const vkclouds::CloudDesc back = read(json);
  EXPECT_EQ(written(back), json);
  EXPECT_EQ(back.simulation.gridY, 12u);
  EXPECT_EQ(back.simulation.rule, vkclouds::Rule::DobashiWind);
  EXPECT_EQ(back.simulation.shape.size(), 2u);
  EXPECT_EQ(back.simulation.windLayers, unusualCloud().simulation.windLayers);
  EXPECT_TRUE(back.simulation.dobashiInitialState);
  EXPECT_FALSE(back.simulation.dynamics);
  EXPECT_EQ(back.simulation.warmUpSteps, 33u);
  EXPECT_EQ(back.simulation.densityRadius, 2u);
  EXPECT_EQ(back.placement.quarterTurns, 3u);
  EXPECT_TRUE(back.placement.mirrored);
  EXPECT_FLOAT_EQ(back.placement.velocity.z, -1.5f);
  EXPECT_EQ(back.optics.octaves, 4);
  EXPECT_DOUBLE_EQ(back.optics.octaveEccentricity, 0.3);
  EXPECT_EQ(back.optics.model, vkclouds::ScatteringModel::Octaves);
  EXPECT_DOUBLE_EQ(back.optics.forwardSolidAngle, 0.6);
}

TEST(CloudJsonRoundTrip, EachScatteringModelTakesItsOwnDefaultsAndRefusesTheOthersKeys) {
  const vkclouds::CloudDesc octaves = read(R"({"multiple_scattering": {"model": "octaves"}})");
  const vkclouds::Optics expected = vkclouds::Optics::octavesModel();
  EXPECT_EQ(octaves.optics.model, vkclouds::ScatteringModel::Octaves);
  EXPECT_DOUBLE_EQ(octaves.optics.octaveAttenuation, expected.octaveAttenuation);
  EXPECT_DOUBLE_EQ(octaves.optics.ambient, expected.ambient);
  vkclouds::CloudDesc orders = read(R"({"multiple_scattering": {"escape": 0.5, "contribution": 1.5, "orders": 0.6}})");
  EXPECT_EQ(orders.optics.model, vkclouds::ScatteringModel::Orders) << "the default model";
  EXPECT_DOUBLE_EQ(orders.optics.escape, 0.5);
  EXPECT_DOUBLE_EQ(orders.optics.orders, 0.6);
  EXPECT_DOUBLE_EQ(orders.optics.octaveAttenuation, vkclouds::Optics{}.octaveAttenuation);
  EXPECT_EQ(written(read(written(orders))), written(orders));
  vkclouds::CloudDesc escape = read(R"({"multiple_scattering": {"model": "escape", "contribution": 1.5}})");
  EXPECT_EQ(escape.optics.model, vkclouds::ScatteringModel::Escape);
  EXPECT_DOUBLE_EQ(escape.optics.escape, vkclouds::Optics::escapeModel().escape) << "the escape model's own constants";
  EXPECT_DOUBLE_EQ(escape.optics.octaveContribution, 1.5);
  EXPECT_EQ(written(read(written(escape))), written(escape));
  for (const char* refused : {R"({"forward_solid_angle": 0.3})", R"({"multiple_scattering": {"model": "octaves", "escape": 1}})",
                              R"({"multiple_scattering": {"model": "octaves", "contribution": 1.5}})",
                              R"({"multiple_scattering": {"model": "escape", "orders": 0.5}})",
                              R"({"multiple_scattering": {"orders": 11}})",
                              R"({"multiple_scattering": {"model": "diffusion"}})"}) {
    vkclouds::CloudDesc cloud;
    const vkclouds::Error error = vkclouds::parseCloudJson(refused, "models", ".", cloud);
    EXPECT_FALSE(error.ok()) << refused;
  }
}

TEST(CloudJsonRoundTrip, TheDefaultCloudReadsBackAsTheDefault) {
  const std::string json = written(vkclouds::CloudDesc{});
  EXPECT_EQ(written(read(json)), json);
  EXPECT_EQ(written(read("{}")), json);
  EXPECT_EQ(json.find("\"shape\""), std::string::npos) << "the default cumulus is not spelt out";
  EXPECT_EQ(json.find("\"radius\""), std::string::npos) << "radius 0 means the quality's: not written";
}

TEST(CloudJsonRoundTrip, AStaticCloudNamesItsDensityFile) {
  const std::filesystem::path dir = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "tests" / "json_round_trip";
  std::filesystem::create_directories(dir);
  vkclouds::CloudDesc cloud = unusualCloud();
  cloud.isStatic = true;
  cloud.staticDensity = {3, 2, 2, {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1.0f, 0.25f}};
  engine::writeNpyFloats(dir / "static.npy", {2, 2, 3}, cloud.staticDensity.values);
  std::string json;
  EXPECT_NE(vkclouds::writeCloudJson(cloud, "", json).message().find("needs the name of the .npy file"), std::string::npos);
  json = written(cloud, "static.npy");
  const vkclouds::CloudDesc back = read(json, dir.string());
  EXPECT_TRUE(back.isStatic);
  EXPECT_EQ(back.staticDensity.gridX, 3u);
  EXPECT_EQ(back.staticDensity.values, cloud.staticDensity.values);
  EXPECT_EQ(written(back, "static.npy"), json);
  for (const std::string_view key : vkclouds::kSimulationKeys)
    EXPECT_EQ(json.find("\"" + std::string(key) + "\""), std::string::npos) << key << ": a static cloud has no simulation";
}

TEST(CloudJsonRoundTrip, ASimulationKeyBesideADensityFileIsRefusedNotIgnored) {
  vkclouds::CloudDesc cloud;
  for (const char* json : {R"({"density_file": "d.npy", "rule": "dobashi"})", R"({"dynamics": false, "density_file": "d.npy"})"}) {
    const vkclouds::Error error = vkclouds::parseCloudJson(json, "static.json", ".", cloud);
    EXPECT_NE(error.message().find("has no effect with density_file"), std::string::npos) << error.message();
  }
}

TEST(QualityJsonRoundTrip, EveryKnobReadsBack) {
  vkclouds::Quality quality = vkclouds::qualityPreset(vkclouds::QualityPreset::Low);
  quality.samplesPerVoxel = 1.75;
  quality.maxSteps = 300;
  quality.lightUpdateInterval = 0.35;
  quality.densityRadius = 2;
  quality.jitter = false;
  quality.transmittanceCutoff = 0.05;
  quality.maxDistance = 42000.0;
  quality.updateBudgetMs = 2.5;
  quality.catchUpSteps = 3;
  quality.lodPixelsPerCell = 1.5;
  quality.lodMinimum = 0.4;
  quality.tinyCloudPixels = 24.0;
  quality.lightCellDepth = 4.5;
  quality.fullResolutionPixels = 2500.0;
  quality.shadowMapSize = 256;
  quality.shadowDistance = 9000.0;
  quality.interCloudShadows = false;
  quality.lightUpdateFrames = 1;
  quality.lightSweep = vkclouds::LightSweep::PerSlice;
  quality.scatteringOrders = 3;
  std::string json;
  ASSERT_TRUE(vkclouds::writeQualityJson(quality, json).ok());
  vkclouds::Quality back;  // the defaults: every knob must come from the text
  const vkclouds::Error error = vkclouds::parseQualityJson(json, "round trip", back);
  ASSERT_TRUE(error.ok()) << error.message();
  EXPECT_EQ(vkclouds::describe(back), vkclouds::describe(quality));
  std::string again;
  ASSERT_TRUE(vkclouds::writeQualityJson(back, again).ok());
  EXPECT_EQ(again, json);
}

}  // namespace
