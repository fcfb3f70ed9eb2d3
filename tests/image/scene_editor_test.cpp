// sky_scene's panel logic on lavapipe, without a window: edits reach the
// picture (a paused cloud stays as it is, new optics and sun relight it, a
// reseed makes another cloud where the old one had drifted to), and a scene
// saved after edits reopens as the very picture it was saved from.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "engine/platform/headless_target.h"
#include "samples/sky_scene/scene_editor.h"
#include "samples/sky_scene/scene_loader.h"
#include "samples/sky_scene/scene_saver.h"
#include "samples/sky_scene/sky_options.h"
#include "tests/support/gpu_test.h"

namespace engine {
namespace {

constexpr VkExtent2D kExtent{96, 54};

// A small drifting cumulus, an instance of it turned a quarter, and the default camera's sky.
sky_scene::SceneSettings driftingScene() {
  sky_scene::SceneSettings settings;
  vkclouds::CloudDesc cloud = sky_scene::defaultCloud();
  // The escape model: the orders model's light converges over its updates (light_orders.h), so its picture, too,
  // depends on the updates before it, and a reopened scene would not give the same bits.
  cloud.optics = vkclouds::Optics::escapeModel();
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 24;
  cloud.simulation.warmUpSteps = 15;
  cloud.placement.velocity = {40.0f, 0.0f, 0.0f};
  vkclouds::CloudDesc instance = cloud;
  instance.placement.center.x -= 1800.0f;
  instance.placement.quarterTurns = 1;
  settings.clouds = {cloud, instance};
  settings.densityOf = {0, 0};
  settings.quality = vkclouds::qualityPreset(vkclouds::QualityPreset::Medium);
  settings.quality.jitter = false;
  // Every pixel every frame: with temporal reprojection a frame also depends on the frames before it, so
  // neither two draws at one time nor a reopened scene would give the same bits.
  settings.quality.temporal = 1;
  return settings;
}

// Channels that differ by more than `tolerance`.
int differing(const Rgba8Image& a, const Rgba8Image& b, int tolerance = 1) {
  int count = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) count += std::abs(int(a.pixels[i]) - int(b.pixels[i])) > tolerance;
  return count;
}

class SceneEditorTest : public testing::GpuTest {
 protected:
  struct Sky {
    Sky(GpuContext& context, const sky_scene::SceneSettings& settings)
        : target(context, kExtent), renderer(context, settings, target.format()), recorder(context), editor(renderer) {}
    Rgba8Image draw(double seconds) {
      renderer.drawFrame(recorder, target, renderer.settings().camera, seconds);
      recorder.finish();
      return target.pixels();
    }
    HeadlessTarget target;
    sky_scene::SkyRenderer renderer;
    FrameRecorder recorder;
    sky_scene::SceneEditor editor;
  };
};

TEST_F(SceneEditorTest, APausedCloudStaysAsItIsAndEditsRelightIt) {
  Sky sky(context(), driftingScene());
  for (int f = 0; f < 10; ++f) sky.draw(0.1 * f);
  vkclouds::Simulation paused = sky.editor.scene().clouds[0].simulation;
  paused.dynamics = false;
  sky.editor.setSimulation(1, paused);  // through the instance: the one simulation both show
  EXPECT_FALSE(sky.editor.scene().clouds[0].simulation.dynamics);
  const Rgba8Image first = sky.draw(1.0);
  EXPECT_EQ(differing(first, sky.draw(1.0)), 0) << "paused, at the same time: the same picture";

  vkclouds::Optics darker = sky.editor.scene().clouds[0].optics;
  darker.albedo = 0.5;
  sky.editor.setOptics(0, darker);
  const Rgba8Image relit = sky.draw(1.0);
  std::printf("albedo 0.5: %d channels changed\n", differing(first, relit));
  EXPECT_GT(differing(first, relit), 100);
  sky.editor.setSun(200.0f, 25.0f);
  EXPECT_GT(differing(relit, sky.draw(1.0)), 100) << "a new sun relights the sky and the clouds";
  EXPECT_FLOAT_EQ(sky.editor.scene().environment.sunAzimuthDegrees, 200.0f);
}

TEST_F(SceneEditorTest, AReseedMakesAnotherCloudWhereTheOldOneHadDrifted) {
  Sky sky(context(), driftingScene());
  const Rgba8Image before = sky.draw(2.0);
  sky.editor.restart(0, true, 2.0);
  EXPECT_EQ(sky.editor.scene().clouds[0].simulation.seed, 2u);
  EXPECT_EQ(sky.editor.scene().clouds[1].simulation.seed, 2u) << "the instance shows the new simulation";
  EXPECT_FLOAT_EQ(sky.editor.scene().clouds[0].placement.center.x, driftingScene().clouds[0].placement.center.x + 80.0f);
  vkclouds::CloudStatus status;
  ASSERT_TRUE(sky.renderer.clouds().cloudStatus(sky.renderer.cloudIds()[1], status).ok());
  EXPECT_EQ(status.steps, 15u) << "started again from its warm-up";
  const Rgba8Image reseeded = sky.draw(2.0);
  std::printf("reseeded: %d channels changed\n", differing(before, reseeded));
  EXPECT_GT(differing(before, reseeded), 100);
}

TEST_F(SceneEditorTest, ASavedSceneReopensAsThePictureItWasSavedFrom) {
  Sky sky(context(), driftingScene());
  for (int f = 0; f < 10; ++f) sky.draw(0.1 * f);
  vkclouds::Simulation paused = sky.editor.scene().clouds[0].simulation;
  paused.dynamics = false;
  sky.editor.setSimulation(0, paused);
  vkclouds::Optics optics = sky.editor.scene().clouds[1].optics;
  optics.phaseG = 0.5;
  sky.editor.setOptics(1, optics);
  sky.editor.setSun(150.0f, 20.0f);
  sky.editor.setExposure(1.3f);
  // The new sun's light may be spread over frames (Quality::lightUpdateFrames: as many as the budget needs,
  // the default), then one more.
  for (uint32_t f = 0; f < 8; ++f) sky.draw(1.5);
  const Rgba8Image saved = sky.draw(1.5);

  const std::filesystem::path file = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "tests" / "edited_scene.json";
  sky_scene::saveSceneFile(file, sky.editor.snapshot(sky.renderer.settings().camera, 1.5));
  sky_scene::SceneSettings reopened;
  sky_scene::applySceneFile(file, reopened);
  Sky again(context(), reopened);
  const Rgba8Image reopenedImage = again.draw(0.0);
  EXPECT_EQ(differing(saved, reopenedImage, 0), 0) << "bit for bit";
}

}  // namespace
}  // namespace engine
