// Large scenes through the public API: a cloud the view does not need records
// nothing and catches up a bounded number of steps when it is back; clouds of
// one rate step on different frames; the update budget caps each frame's
// steps and light updates without starving any cloud.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "engine/gpu/transfer.h"
#include "modules/clouds/light/light_orders.h"
#include "tests/api/api_scene_fixture.h"

namespace {

using namespace api_test;

TEST_F(ApiSceneTest, ACloudOutsideTheViewOrTooFarRecordsNothing) {
  makeContext({});
  const vkclouds::CloudId ahead = add(cloudAt(0.0f, 2000.0f)), behind = add(cloudAt(0.0f, -2000.0f));
  const vkclouds::FrameStats first = frame(0.0);
  EXPECT_EQ(first.clouds, 2u);
  EXPECT_EQ(first.culled, 1u);
  // The one behind was never lit: it is lit once, to cast its shadow on the clouds in view (inter-cloud shadows
  // are on by default; CloudShadowTest.ACloudNeverInViewCastsItsShadowFromTheFirstFrame has its ground shadow).
  EXPECT_EQ(first.lightUpdates, 2u) << "the cloud in view, and once the one behind";
  for (int i = 1; i <= 10; ++i) frame(0.1 * i);
  EXPECT_TRUE(status(behind).culled);
  EXPECT_EQ(status(behind).steps, 0u) << "its simulation paused";
  EXPECT_EQ(status(behind).lightUpdates, 1u) << "and no light sweep after the first";
  EXPECT_GE(status(ahead).steps, 9u) << "10 steps a second for a second";

  vkclouds::Quality nearOnly;
  nearOnly.maxDistance = 1500.0;
  ASSERT_TRUE(clouds_->setQuality(nearOnly).ok());
  const uint64_t steps = status(ahead).steps;
  EXPECT_EQ(frame(1.5).culled, 2u) << "1.8 km away is beyond 1.5 km";
  EXPECT_EQ(status(ahead).steps, steps);
}

TEST_F(ApiSceneTest, ACloudOutOfViewIsLitOnlyWhereItsShadowCanBeSeen) {
  vkclouds::Quality quality;
  quality.interCloudShadows = false;  // and this host never asks for the shadow map: no one sees a shadow
  makeContext(quality);
  const vkclouds::CloudId behind = add(cloudAt(0.0f, -2000.0f));
  add(cloudAt(0.0f, 2000.0f));
  for (int i = 0; i <= 5; ++i) frame(0.1 * i);
  EXPECT_TRUE(status(behind).culled);
  EXPECT_EQ(status(behind).lightUpdates, 0u);

  quality.interCloudShadows = true;
  quality.shadowDistance = 1000.0;  // 2 km behind is beyond the shadows' reach
  makeContext(quality);
  const vkclouds::CloudId far = add(cloudAt(0.0f, -2000.0f));
  for (int i = 0; i <= 5; ++i) frame(0.1 * i);
  EXPECT_EQ(status(far).lightUpdates, 0u);
}

TEST_F(ApiSceneTest, ReadDensityGivesWhatTheFrameMarchedAndWhereItsBoxWas) {
  makeContext({});
  vkclouds::CloudDesc still = cloudAt(0.0f, 2000.0f);
  still.isStatic = true;
  still.staticDensity = {4, 2, 3, std::vector<float>(24)};
  for (std::size_t i = 0; i < 24; ++i) still.staticDensity.values[i] = static_cast<float>(i) / 23.0f;
  still.placement.velocity = {10.0f, 0.0f, 0.0f};
  const vkclouds::CloudId staticId = add(still), simulated = add(cloudAt(300.0f, 2000.0f));
  frame(0.0);
  frame(2.0);
  std::vector<float> values;
  uint32_t size[3];
  vkclouds::Vec3 boxMin, boxSize;
  ASSERT_TRUE(clouds_->readDensity(staticId, values, size, boxMin, boxSize).ok());
  EXPECT_EQ(values, still.staticDensity.values);
  EXPECT_EQ(size[0], 4u);
  EXPECT_EQ(size[1], 2u);
  EXPECT_EQ(size[2], 3u);
  EXPECT_FLOAT_EQ(boxMin.x, -200.0f + 20.0f) << "drifted 10 m/s for 2 s";
  EXPECT_FLOAT_EQ(boxMin.y, 1200.0f - 150.0f);
  EXPECT_FLOAT_EQ(boxSize.z, 400.0f);
  ASSERT_TRUE(clouds_->readDensity(simulated, values, size, boxMin, boxSize).ok());
  EXPECT_EQ(values.size(), 16u * 16u * 16u);
  EXPECT_GT(*std::max_element(values.begin(), values.end()), 0.0f) << "a formed cloud";
  EXPECT_LE(*std::max_element(values.begin(), values.end()), 1.0f);
  EXPECT_FALSE(clouds_->readDensity(vkclouds::CloudId{}, values, size, boxMin, boxSize).ok());
}

TEST_F(ApiSceneTest, ACloudBackInViewCatchesUpAtMostCatchUpSteps) {
  for (uint32_t catchUp : {8u, 3u}) {
    vkclouds::Quality quality;
    quality.catchUpSteps = catchUp;
    makeContext(quality);
    const vkclouds::CloudId id = add(cloudAt(0.0f, 2000.0f));
    frame(0.0);
    for (double t = 1.0; t <= 10.0; t += 1.0) EXPECT_EQ(frame(t, kSouth).culled, 1u);
    const uint64_t before = status(id).steps;
    uint32_t caughtUp = 0;
    for (int i = 0; i < 5; ++i) caughtUp += frame(10.0).caSteps;  // the same instant: only missed steps run
    EXPECT_EQ(caughtUp, catchUp) << "100 steps were missed; at most catchUpSteps run, 4 a frame";
    EXPECT_EQ(status(id).steps, before + catchUp);
    uint32_t after = 0;
    for (int i = 1; i <= 10; ++i) after += frame(10.0 + 0.1 * i).caSteps;
    EXPECT_GE(after, 9u) << "and the clock runs on from there";
    EXPECT_LE(after, 11u);
  }
}

TEST_F(ApiSceneTest, CloudsOfOneRateStepOnDifferentFrames) {
  vkclouds::Quality quality;
  quality.updateBudgetMs = 0.0;  // no budget: the spreading is the clocks' phases alone
  makeContext(quality);
  for (int i = 0; i < 12; ++i) add(cloudAt(-1100.0f + 200.0f * static_cast<float>(i), 3000.0f));
  frame(0.0);
  uint32_t total = 0, worst = 0;
  for (int f = 1; f <= 60; ++f) {  // one second at 60 Hz, 10 steps a second each: 2 steps a frame on average
    const vkclouds::FrameStats stats = frame(f / 60.0);
    EXPECT_EQ(stats.culled, 0u);
    total += stats.caSteps;
    worst = std::max(worst, stats.caSteps);
  }
  EXPECT_GE(total, 12u * 9u);
  EXPECT_LE(worst, 4u) << "in phase, all 12 would step on every sixth frame";
}

// The orders' iterations an update are a light setting: setQuality relights the clouds with them, and the budget's
// cost model counts them (ordersIterationMs each).
TEST_F(ApiSceneTest, ScatteringOrdersTakeEffectAtOnce) {
  vkclouds::Quality quality;
  quality.updateBudgetMs = 0.0;
  makeContext(quality);
  add(cloudAt(0.0f, 3000.0f));
  const double one = frame(0.0).estimatedUpdateMs;  // the first light
  EXPECT_GT(one, 0.0);
  quality.scatteringOrders = 8;
  ASSERT_TRUE(clouds_->setQuality(quality).ok());
  const vkclouds::FrameStats relit = frame(0.0);
  EXPECT_EQ(relit.lightUpdates, 1u) << "the light is rebuilt and swept again";
  EXPECT_NEAR(relit.estimatedUpdateMs - one, 7 * clouds::ordersIterationMs({8, 8, 8}), 1e-6) << "seven iterations more";
}

TEST_F(ApiSceneTest, TheUpdateBudgetCapsEachFrameAndStarvesNoCloud) {
  vkclouds::Quality quality;
  quality.updateBudgetMs = 0.6;  // about two 16^3 steps (0.24 ms each by the cost model) or half a light (0.62 ms)
  makeContext(quality);
  std::vector<vkclouds::CloudId> ids;
  for (int i = 0; i < 12; ++i) ids.push_back(add(cloudAt(-1100.0f + 200.0f * static_cast<float>(i), 3000.0f + 300.0f * static_cast<float>(i % 3))));
  const vkclouds::FrameStats first = frame(0.0);
  EXPECT_EQ(first.lightUpdates, 12u) << "a cloud is never drawn unlit: first lights run whatever the budget";
  uint32_t deferredFrames = 0;
  for (int f = 1; f <= 120; ++f) {
    const vkclouds::FrameStats stats = frame(f / 60.0);
    EXPECT_LE(stats.estimatedUpdateMs, quality.updateBudgetMs + 1e-9) << "frame " << f;
    deferredFrames += stats.deferred > 0;
  }
  EXPECT_GT(deferredFrames, 60u) << "12 clouds want about 5 ms a frame: the budget bites";
  for (const vkclouds::CloudId id : ids) {
    const vkclouds::CloudStatus s = status(id);
    EXPECT_GE(s.steps, 2u) << "cloud " << id.value << " was served";
    EXPECT_GE(s.lightUpdates, 2u) << "cloud " << id.value;
    EXPECT_LT(s.framesWaited, 60u);
  }
}

// A light spread over frames and relit one update after another (the density changes with every step) does not
// starve its own cloud's steps: where a step and the light's share do not fit the budget together, the share
// waits a frame (grantWork), as it does beside the parts of a step run ahead. Taking the share first, the cloud had
// stepped only between two updates.
TEST_F(ApiSceneTest, ACloudKeepsItsStepRateWhileItsLightIsSpreadOverFrames) {
  vkclouds::Quality quality;
  quality.updateBudgetMs = 0.01;  // no step and share fit together
  quality.lightUpdateFrames = 8;
  quality.lightUpdateInterval = 0.0;
  makeContext(quality);
  const vkclouds::CloudId id = add(cloudAt(0.0f, 3000.0f));
  frame(0.0);
  const uint64_t steps = status(id).steps, lights = status(id).lightUpdates;
  for (int f = 1; f <= 120; ++f) frame(f / 60.0);
  const vkclouds::CloudStatus s = status(id);
  EXPECT_GE(s.steps - steps, 19u) << "10 steps a second for two seconds";
  // Of every 6 frames, 3 hold a step's parts (its CA pass and smoothing run ahead, then the step): an update of 8
  // shares takes about 16 frames.
  EXPECT_GE(s.lightUpdates - lights, 6u) << "the light goes on between the steps";
}

// A static blob of `grid` cells (deterministic) straight ahead, `metres` away, drawn with the level of detail and
// without it: the level of detail, the light volume's cells, and the difference over the cloud's pixels.
struct LodRun {
  double lod = 1.0;
  uint64_t lightCells = 0, fullLightCells = 0;
  int covered = 0, worst = 0;  // pixels the full-detail march changed from the sky; the largest channel difference there
  double mean = 0.0;
};

class ApiLodTest : public ApiSceneTest {
 protected:
  LodRun runAt(glm::uvec3 grid, float metres) {
    vkclouds::Quality withLod;
    withLod.renderScale = 1.0;
    withLod.jitter = false;
    withLod.tinyCloudPixels = 0.0;  // the level of detail alone (ApiRenderTest.TinyClouds* test the tiny clouds' march)
    vkclouds::Quality without = withLod;
    without.lodPixelsPerCell = 0.0;
    LodRun run;
    std::vector<std::byte> pixels[2];
    for (int full = 0; full < 2; ++full) {
      makeContext(full ? without : withLod);
      vkclouds::CloudDesc cloud;
      cloud.isStatic = true;
      cloud.staticDensity = {grid.x, grid.y, grid.z, std::vector<float>(grid.x * grid.y * grid.z, 0.0f)};
      for (uint32_t z = 0; z < grid.z; ++z)  // a smooth blob, as clouds are
        for (uint32_t y = 0; y < grid.y; ++y)
          for (uint32_t x = 0; x < grid.x; ++x) {
            const glm::vec3 p = (glm::vec3(x, y, z) + 0.5f) / glm::vec3(grid) - 0.5f;
            cloud.staticDensity.values[(z * grid.y + y) * grid.x + x] = std::exp(-glm::dot(p, p) / 0.06f);
          }
      cloud.placement.center = {0.0f, 1000.0f + 0.1f * metres, -metres};
      cloud.placement.size = {900.0f, 400.0f, 900.0f};
      const vkclouds::CloudId id = add(cloud);
      frame(0.0);
      pixels[full] = engine::readImage(context(), images_->color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      (full ? run.fullLightCells : run.lightCells) = status(id).lightCells;
      if (!full) run.lod = status(id).levelOfDetail;
      clouds_.reset();
    }
    const auto sky = [](float c) { return static_cast<int>(std::lround(c * 255.0f)); };
    double sum = 0.0;
    for (std::size_t p = 0; p < pixels[0].size() / 4; ++p) {
      int fromSky = 0, d = 0;
      for (int c = 0; c < 3; ++c) {
        fromSky += std::abs(int(pixels[1][p * 4 + c]) - sky(api_test::kSky.float32[c]));
        d = std::max(d, std::abs(int(pixels[0][p * 4 + c]) - int(pixels[1][p * 4 + c])));
      }
      if (fromSky <= 3) continue;
      ++run.covered;
      run.worst = std::max(run.worst, d);
      sum += d;
    }
    run.mean = run.covered > 0 ? sum / run.covered : 0.0;
    std::printf("%6.0f m: level of detail %.2f, light cells %llu of %llu, %d cloud pixels; against full detail: mean %.2f / 255, "
                "worst %d\n", metres, run.lod, static_cast<unsigned long long>(run.lightCells),
                static_cast<unsigned long long>(run.fullLightCells), run.covered, run.mean, run.worst);
    return run;
  }
};

TEST_F(ApiLodTest, TheLevelOfDetailFallsWithSizeOnScreenAndNeverPops) {
  double previousLod = 1.0;
  for (float metres = 1000.0f; metres <= 16000.0f; metres *= 1.41421356f) {
    const LodRun run = runAt({12, 8, 12}, metres);
    EXPECT_LE(run.lod, previousLod + 1e-9) << "farther, never finer";
    previousLod = run.lod;
    EXPECT_GT(run.covered, 0);
    EXPECT_LT(run.mean, 3.0) << "at " << metres << " m the reduced march looks like the full one";
    EXPECT_LE(run.worst, 8) << "no pixel pops";
    EXPECT_EQ(run.lightCells, run.fullLightCells) << "a 6x4x6 light volume is not made coarser";
  }
  EXPECT_LT(previousLod, 0.5) << "16 km away the cloud marches far fewer samples";
}

// A cloud of a fine grid far away lights a volume half as fine on each axis, and still looks like the full one.
TEST_F(ApiLodTest, AFarFineCloudLightsACoarserVolumeWithoutPopping) {
  bool coarse = false;
  for (float metres = 700.0f; metres <= 8000.0f; metres *= 1.41421356f) {
    const LodRun run = runAt({32, 32, 32}, metres);
    EXPECT_EQ(run.fullLightCells, 16u * 16u * 16u);
    if (run.lod < 0.45) {
      EXPECT_EQ(run.lightCells, 8u * 8u * 8u) << "half as fine on each axis";
    } else if (run.lod > 0.55) {
      EXPECT_EQ(run.lightCells, run.fullLightCells);
    }
    coarse = coarse || run.lightCells < run.fullLightCells;
    EXPECT_LT(run.mean, 3.0) << "at " << metres << " m";
    EXPECT_LE(run.worst, 8) << "no pixel pops";
  }
  EXPECT_TRUE(coarse) << "the far cloud's light was made coarser";
}

// In one context: a fine cloud moved far gets the coarse light, keeps it inside the band between the two thresholds,
// and gets the fine one back when it comes near; each new light is lit in the frame it is made.
TEST_F(ApiLodTest, TheCoarseLightSwitchesOnlyAcrossTheBand) {
  makeContext({});
  vkclouds::CloudDesc cloud;
  cloud.isStatic = true;
  cloud.staticDensity = {32, 32, 32, std::vector<float>(32 * 32 * 32, 0.3f)};
  cloud.placement.size = {900.0f, 400.0f, 900.0f};
  auto at = [&](float metres) {
    vkclouds::Placement p = cloud.placement;
    p.center = {0.0f, 1000.0f + 0.1f * metres, -metres};
    return p;
  };
  cloud.placement = at(700.0f);
  const vkclouds::CloudId id = add(cloud);
  frame(0.0);
  const uint64_t fine = status(id).lightCells;
  struct Step {
    float metres;
    bool coarse;
  };
  double t = 0.0;
  // The level of detail: 1 at 700 m, 0.25 at 3 km, 0.47 at 1.42 km (in the band), 0.71 at 1.1 km.
  for (const Step& step : {Step{3000.0f, true}, Step{1420.0f, true}, Step{1100.0f, false}, Step{1420.0f, false}}) {
    ASSERT_TRUE(clouds_->setPlacement(id, at(step.metres)).ok());
    const uint64_t lights = status(id).lightUpdates;
    frame(t += 0.5);
    const vkclouds::CloudStatus s = status(id);
    std::printf("%5.0f m: level of detail %.2f, light cells %llu\n", step.metres, s.levelOfDetail,
                static_cast<unsigned long long>(s.lightCells));
    EXPECT_EQ(s.lightCells, step.coarse ? fine / 8 : fine) << step.metres << " m";
    EXPECT_GE(s.lightUpdates, lights) << "light updates are counted across the volumes";
  }
}

TEST_F(ApiSceneTest, AFarCloudRelightsAsRarelyAsItsLevelOfDetailSays) {
  vkclouds::Quality quality;
  quality.updateBudgetMs = 0.0;  // no budget: the intervals alone
  makeContext(quality);
  const vkclouds::CloudId near = add(cloudAt(0.0f, 600.0f)), far = add(cloudAt(0.0f, 30000.0f));
  for (int f = 0; f <= 120; ++f) frame(f / 60.0);
  const vkclouds::CloudStatus n = status(near), d = status(far);
  std::printf("near: level of detail %.2f, %llu light updates; far: %.2f, %llu\n", n.levelOfDetail,
              static_cast<unsigned long long>(n.lightUpdates), d.levelOfDetail, static_cast<unsigned long long>(d.lightUpdates));
  EXPECT_EQ(n.levelOfDetail, 1.0);
  EXPECT_EQ(d.levelOfDetail, quality.lodMinimum);
  // Every 0.1 s near, every 0.4 s far, over 2 s (plus the first light each).
  EXPECT_GE(n.lightUpdates, 15u);
  EXPECT_LE(d.lightUpdates, 7u);
  EXPECT_GE(d.lightUpdates, 4u);
}

TEST_F(ApiSceneTest, InstancesShareOneSimulationSteppedOnceForAll) {
  vkclouds::Quality quality;
  quality.updateBudgetMs = 0.0;
  makeContext(quality);
  const uint64_t empty = clouds_->memory().deviceBytes;
  const vkclouds::CloudId source = add(cloudAt(-600.0f, 3000.0f));
  const uint64_t oneCloud = clouds_->memory().deviceBytes - empty;
  std::vector<vkclouds::CloudId> instances;
  for (int i = 0; i < 3; ++i) {
    vkclouds::Placement placement = cloudAt(static_cast<float>(i) * 500.0f, 3200.0f).placement;
    vkclouds::CloudId id;
    ASSERT_TRUE(clouds_->addInstance(source, placement, id).ok());
    instances.push_back(id);
  }
  const uint64_t perInstance = (clouds_->memory().deviceBytes - empty - oneCloud) / 3;
  std::printf("a 16^3 cloud holds %llu bytes, an instance of it %llu\n", static_cast<unsigned long long>(oneCloud),
              static_cast<unsigned long long>(perInstance));
  EXPECT_LT(perInstance, oneCloud / 3) << "an instance holds a light volume, not a simulation";
  uint32_t steps = 0;
  for (int f = 0; f <= 60; ++f) {
    const vkclouds::FrameStats stats = frame(f / 60.0);
    EXPECT_EQ(stats.culled, 0u);
    steps += stats.caSteps;
  }
  EXPECT_GE(steps, 9u);
  EXPECT_LE(steps, 11u) << "one simulation at 10 steps a second, however many clouds show it";
  for (const vkclouds::CloudId id : instances) {
    EXPECT_EQ(status(id).steps, status(source).steps);
    EXPECT_GE(status(id).lightUpdates, 2u) << "each relights its own volume (at its level of detail's interval)";
  }
}

TEST_F(ApiSceneTest, AnInstanceKeepsItsSimulationGoingWhenTheSourceIsCulledOrRemoved) {
  vkclouds::Quality quality;
  quality.updateBudgetMs = 0.0;
  makeContext(quality);
  const vkclouds::CloudId source = add(cloudAt(0.0f, -2000.0f));  // behind the camera
  vkclouds::CloudId instance;
  ASSERT_TRUE(clouds_->addInstance(source, cloudAt(0.0f, 2000.0f).placement, instance).ok());
  for (int f = 0; f <= 30; ++f) frame(f / 60.0);
  EXPECT_TRUE(status(source).culled);
  EXPECT_FALSE(status(instance).culled);
  const uint64_t steps = status(instance).steps;
  EXPECT_GE(steps, 4u) << "in view through its instance, the simulation steps";
  ASSERT_TRUE(clouds_->removeCloud(source).ok());
  for (int f = 31; f <= 60; ++f) frame(f / 60.0);
  EXPECT_GE(status(instance).steps, steps + 4u) << "the instance holds the simulation";
}

TEST_F(ApiSceneTest, AnInstanceLooksLikeItsSourcePlacedThere) {
  vkclouds::Quality quality;
  quality.renderScale = 1.0;
  quality.jitter = false;
  vkclouds::CloudDesc cloud = cloudAt(0.0f, 2000.0f);
  cloud.isStatic = true;
  cloud.staticDensity = {8, 8, 8, std::vector<float>(512, 0.0f)};
  for (uint32_t i = 0; i < 512; ++i)
    if ((i % 8) > 1 && (i % 8) < 6 && (i / 8 % 8) > 1 && (i / 8 % 8) < 6 && i / 64 > 1 && i / 64 < 6) cloud.staticDensity.values[i] = 0.7f;
  const vkclouds::Placement there = cloudAt(150.0f, 1800.0f).placement;
  makeContext(quality);
  vkclouds::CloudId source = add(cloud), instance;
  ASSERT_TRUE(clouds_->addInstance(source, there, instance).ok());
  ASSERT_TRUE(clouds_->removeCloud(source).ok());  // only the instance is drawn
  frame(0.0);
  frame(0.0);
  const std::vector<std::byte> instanced = engine::readImage(context(), images_->color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  makeContext(quality);
  cloud.placement = there;
  add(cloud);
  frame(0.0);
  frame(0.0);  // as many frames as the instance: its picture depends on the frames before (light, reprojection)
  const std::vector<std::byte> placed = engine::readImage(context(), images_->color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  int covered = 0;  // pixels the cloud changed from the sky
  for (std::size_t p = 0; p < placed.size() / 4; ++p)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(placed[p * 4 + c]) - static_cast<int>(std::lround(api_test::kSky.float32[c] * 255.0f))) > 2) {
        ++covered;
        break;
      }
  EXPECT_GT(covered, 10) << "the cloud is on screen";
  EXPECT_TRUE(instanced == placed) << "the same density, box and light: the same image, bit for bit";
}

// Pixels that differ from the cleared sky by more than 2/255 in a channel.
int skyChanged(const std::vector<std::byte>& image) {
  int covered = 0;
  for (std::size_t p = 0; p < image.size() / 4; ++p)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(image[p * 4 + c]) - static_cast<int>(std::lround(kSky.float32[c] * 255.0f))) > 2) {
        ++covered;
        break;
      }
  return covered;
}

// An instance turned a quarter clockwise (seen from above) and mirrored looks like a cloud whose density was turned
// so on the CPU: mirrored in x first, then the density's +x turned to the world's +z.
TEST_F(ApiSceneTest, ATurnedMirroredInstanceLooksLikeItsDensityTurnedSo) {
  vkclouds::Quality quality;
  quality.renderScale = 1.0;
  quality.jitter = false;
  const uint32_t nx = 10, ny = 6, nz = 8;
  vkclouds::CloudDesc cloud = cloudAt(0.0f, 1800.0f);
  cloud.isStatic = true;
  cloud.staticDensity = {nx, ny, nz, std::vector<float>(nx * ny * nz, 0.0f)};
  for (uint32_t z = 1; z + 1 < nz; ++z)  // a wedge: thick at low x and z, thin towards high x and z
    for (uint32_t y = 1; y + 1 < ny; ++y)
      for (uint32_t x = 1; x + 1 < nx; ++x)
        if (x + z < 10) cloud.staticDensity.values[(z * ny + y) * nx + x] = 0.9f - 0.08f * static_cast<float>(x + z);
  vkclouds::Placement there = cloudAt(150.0f, 1700.0f).placement;
  auto render = [&](const vkclouds::CloudDesc& desc, const vkclouds::Placement* instanceAt) {
    makeContext(quality);
    vkclouds::CloudId id = add(desc);
    if (instanceAt) {
      vkclouds::CloudId instance;
      EXPECT_TRUE(clouds_->addInstance(id, *instanceAt, instance).ok());
      EXPECT_TRUE(clouds_->removeCloud(id).ok());
    }
    frame(0.0);
    frame(0.0);
    return engine::readImage(context(), images_->color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  };
  const std::vector<std::byte> unturned = render(cloud, &there);
  there.quarterTurns = 1;
  there.mirrored = true;
  const std::vector<std::byte> turned = render(cloud, &there);

  vkclouds::CloudDesc byHand = cloud;  // world cell (i, j, k) of a grid nz x ny x nx shows density cell (nx-1-k, j, nz-1-i)
  byHand.staticDensity = {nz, ny, nx, std::vector<float>(nx * ny * nz)};
  for (uint32_t k = 0; k < nx; ++k)
    for (uint32_t j = 0; j < ny; ++j)
      for (uint32_t i = 0; i < nz; ++i)
        byHand.staticDensity.values[(k * ny + j) * nz + i] = cloud.staticDensity.values[((nz - 1 - i) * ny + j) * nx + (nx - 1 - k)];
  byHand.placement = there;
  byHand.placement.quarterTurns = 0;
  byHand.placement.mirrored = false;
  const std::vector<std::byte> expected = render(byHand, nullptr);

  int worst = 0, differs = 0;
  for (std::size_t b = 0; b < expected.size(); ++b) {
    worst = std::max(worst, std::abs(int(turned[b]) - int(expected[b])));
    differs += std::abs(int(unturned[b]) - int(expected[b])) > 8;
  }
  std::printf("turned instance against the density turned by hand: %d pixels of cloud, worst %d/255; %d bytes differ from the unturned\n",
              skyChanged(expected), worst, differs);
  EXPECT_GT(skyChanged(expected), 20) << "the cloud is on screen";
  EXPECT_LE(worst, 2) << "the same density, turned on the GPU or by hand (0 on lavapipe; filter weights may round apart)";
  EXPECT_GT(differs, 20) << "and not the unturned cloud";
}

TEST_F(ApiSceneTest, AStoppedClockAsksForNoWork) {
  makeContext({});
  const vkclouds::CloudId id = add(cloudAt(0.0f, 600.0f));
  for (int f = 0; f <= 30; ++f) frame(f / 30.0);
  const uint64_t lights = status(id).lightUpdates, steps = status(id).steps;
  for (int f = 0; f < 10; ++f) {  // the host paused: the same time every frame
    const vkclouds::FrameStats stats = frame(1.0);
    EXPECT_EQ(stats.caSteps + stats.lightUpdates + stats.deferred, 0u) << "nothing changes, nothing is due";
  }
  EXPECT_EQ(status(id).lightUpdates, lights);
  EXPECT_EQ(status(id).steps, steps);
  EXPECT_EQ(status(id).framesWaited, 0u);
}

}  // namespace
