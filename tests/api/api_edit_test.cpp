// Editing a living cloud through the public API, as a tuning panel does: new
// optics relight it without a CA step; new CA settings go on from the current
// state (the same settings give the very same simulation, other ones another),
// for every cloud that shows it; a paused simulation steps on request and
// resumes without a burst; what would need a restart is refused by name.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "tests/api/api_scene_fixture.h"

namespace {

using namespace api_test;

class ApiEditTest : public ApiSceneTest {
 protected:
  void SetUp() override {
    ApiSceneTest::SetUp();
    vkclouds::Quality quality;
    quality.updateBudgetMs = 0.0;
    makeContext(quality);
  }
  // A small cumulus ahead, warmed up so that it opens formed.
  static vkclouds::CloudDesc formedCloud(bool dynamics) {
    vkclouds::CloudDesc cloud = cloudAt(0.0f, 2000.0f);
    cloud.simulation.warmUpSteps = 10;
    cloud.simulation.dynamics = dynamics;
    return cloud;
  }
  std::vector<float> light(vkclouds::CloudId id) {
    std::vector<float> values;
    uint32_t size[3];
    EXPECT_TRUE(clouds_->readLightVolume(id, values, size).ok());
    return values;
  }
  // The light of a paused cloud after `edit`, 8 steps asked for, and a frame a second later.
  std::vector<float> lightAfter(const std::function<void(vkclouds::CloudId)>& edit) {
    makeContext({});
    const vkclouds::CloudId id = add(formedCloud(false));
    frame(0.0);
    edit(id);
    EXPECT_EQ(status(id).steps, 10u) << "an edit does not start the simulation again";
    EXPECT_TRUE(clouds_->stepSimulation(id, 8).ok());
    EXPECT_EQ(status(id).steps, 18u);
    // The steps' light update is spread over the cloud's frames (Quality::lightUpdateFrames).
    for (uint32_t f = 0; f < status(id).lightUpdateFrames; ++f) frame(1.0 + f / 60.0);
    EXPECT_EQ(status(id).lightUpdates, 2u) << "the steps relight it";
    return light(id);
  }
  std::string errorOf(const vkclouds::Error& error) { return error.ok() ? "no error" : error.message(); }
};

TEST_F(ApiEditTest, NewOpticsRelightACloudWithoutAStep) {
  const vkclouds::CloudId id = add(formedCloud(false));
  for (int f = 0; f <= 5; ++f) frame(0.1 * f);
  EXPECT_EQ(status(id).steps, 10u) << "a paused cloud opens warmed up and stays so";
  EXPECT_EQ(status(id).lightUpdates, 1u);
  const std::vector<float> before = light(id);
  vkclouds::Optics optics;
  optics.extinction *= 3.0;
  ASSERT_TRUE(clouds_->setOptics(id, optics).ok());
  frame(0.6);
  EXPECT_EQ(status(id).lightUpdates, 2u);
  EXPECT_EQ(status(id).steps, 10u);
  EXPECT_NE(light(id), before) << "a denser cloud lets less light in";
}

TEST_F(ApiEditTest, TheSameSettingsGoOnAsTheSameSimulationAndOthersAsAnother) {
  const std::vector<float> untouched = lightAfter([](vkclouds::CloudId) {});
  const std::vector<float> same = lightAfter([&](vkclouds::CloudId id) {
    EXPECT_TRUE(clouds_->setSimulation(id, formedCloud(false).simulation).ok());
  });
  EXPECT_EQ(same, untouched) << "the state, the step count and so the random numbers go on unchanged";
  const std::vector<float> dissolving = lightAfter([&](vkclouds::CloudId id) {
    vkclouds::Simulation simulation = formedCloud(false).simulation;
    simulation.humidity = 0.0;
    simulation.activation = 0.0;
    simulation.extinction = 0.9;
    simulation.extinctionDelay = 1;
    EXPECT_TRUE(clouds_->setSimulation(id, simulation).ok());
  });
  ASSERT_EQ(dissolving.size(), untouched.size());
  double dissolvingSum = 0.0, untouchedSum = 0.0;
  for (std::size_t i = 0; i < untouched.size(); ++i) {
    dissolvingSum += dissolving[i];
    untouchedSum += untouched[i];
  }
  std::printf("light summed: %.1f going on, %.1f dissolving\n", untouchedSum, dissolvingSum);
  EXPECT_GT(dissolvingSum, untouchedSum * 1.01) << "a dissolving cloud lets more light through";
}

TEST_F(ApiEditTest, EveryCloudShowingTheSimulationGoesOnWithIt) {
  const vkclouds::CloudId source = add(formedCloud(true));
  vkclouds::CloudId instance;
  ASSERT_TRUE(clouds_->addInstance(source, cloudAt(500.0f, 2500.0f).placement, instance).ok());
  for (int f = 0; f <= 10; ++f) frame(0.1 * f);
  vkclouds::Simulation paused = formedCloud(false).simulation;
  ASSERT_TRUE(clouds_->setSimulation(instance, paused).ok());
  const uint64_t steps = status(source).steps;
  for (int f = 11; f <= 20; ++f) frame(0.1 * f);
  EXPECT_EQ(status(source).steps, steps) << "paused through its instance";
  ASSERT_TRUE(clouds_->stepSimulation(source, 3).ok());
  EXPECT_EQ(status(instance).steps, steps + 3);
  paused.dynamics = true;
  ASSERT_TRUE(clouds_->setSimulation(source, paused).ok());
  for (int f = 21; f <= 30; ++f) frame(0.1 * f);
  EXPECT_GE(status(instance).steps, steps + 3 + 9);
  EXPECT_LE(status(instance).steps, steps + 3 + 11) << "resumed at its rate, no catching up on the pause";
}

TEST_F(ApiEditTest, WhatShapesTheStartIsRefusedByName) {
  const vkclouds::CloudId id = add(formedCloud(true));
  vkclouds::Simulation simulation = formedCloud(true).simulation;
  simulation.gridX = 32;
  EXPECT_NE(errorOf(clouds_->setSimulation(id, simulation)).find("the grid changed"), std::string::npos);
  simulation = formedCloud(true).simulation;
  simulation.seed = 7;
  EXPECT_NE(errorOf(clouds_->setSimulation(id, simulation)).find("the seed changed"), std::string::npos);
  simulation = formedCloud(true).simulation;
  simulation.warmUpSteps = 0;
  EXPECT_NE(errorOf(clouds_->setSimulation(id, simulation)).find("warmUpSteps changed"), std::string::npos);
  simulation = formedCloud(true).simulation;
  simulation.extinction = 1.5;
  EXPECT_NE(errorOf(clouds_->setSimulation(id, simulation)).find("p_ext = 1.5"), std::string::npos);
  EXPECT_NE(errorOf(clouds_->stepSimulation(id, 0)).find("steps must be 1 to 10000"), std::string::npos);

  vkclouds::CloudDesc still = cloudAt(0.0f, 3000.0f);
  still.isStatic = true;
  still.staticDensity = {4, 4, 4, std::vector<float>(64, 0.5f)};
  const vkclouds::CloudId staticId = add(still);
  EXPECT_NE(errorOf(clouds_->setSimulation(staticId, simulation)).find("static density"), std::string::npos);
  EXPECT_NE(errorOf(clouds_->stepSimulation(staticId, 1)).find("static density"), std::string::npos);
  frame(0.0);
  EXPECT_EQ(status(id).steps, 10u) << "a refused edit changed nothing";
}

}  // namespace
