// Tier 3: samples/host_engine, a host that is not our engine (standard depth, an sRGB target, two frames in
// flight), against its golden; and its clouds land where sky_scene draws the same cloud from the same camera
// through our engine (reversed depth, an HDR target, the render-graph adapter).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "engine/platform/headless_target.h"
#include "samples/sky_scene/sky_renderer.h"
#include "tests/support/golden_image.h"
#include "tests/support/gpu_test.h"

namespace engine {
namespace {

const std::filesystem::path kOut = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "test-output";

Rgba8Image runHost(const std::string& arguments, const std::string& name) {
  const std::filesystem::path out = kOut / (name + ".png");
  const std::string command = std::string(VKCLOUDS_BINARY_DIR) + "/bin/host_engine --validation --width 160 --height 90 " +
                              arguments + " --out " + out.string() + " > " + (kOut / (name + ".log")).string() + " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command << " (see " << (kOut / (name + ".log")).string() << ")";
  return readPng(out);
}

// The pixels where `with` differs from `without` by more than a few 8-bit steps: where the clouds are.
struct Coverage {
  int pixels = 0;
  double x = 0.0, y = 0.0;  // centroid
};

Coverage coverage(const Rgba8Image& with, const Rgba8Image& without) {
  Coverage c;
  for (uint32_t y = 0; y < with.height; ++y)
    for (uint32_t x = 0; x < with.width; ++x) {
      const std::size_t at = (std::size_t{y} * with.width + x) * 4;
      int difference = 0;
      for (int channel = 0; channel < 3; ++channel) difference += std::abs(with.pixels[at + channel] - without.pixels[at + channel]);
      if (difference <= 12) continue;
      ++c.pixels;
      c.x += x + 0.5;
      c.y += y + 0.5;
    }
  if (c.pixels > 0) {
    c.x /= c.pixels;
    c.y /= c.pixels;
  }
  return c;
}

TEST(HostEngineImage, MatchesItsGolden) {
  const std::string problem = testing::checkGolden("host_engine", runHost("--frames 24", "host_engine"));
  EXPECT_TRUE(problem.empty()) << problem;
}

class HostAgainstSkyScene : public testing::GpuTest {
 protected:
  Rgba8Image renderSky(bool withCloud) {
    sky_scene::SceneSettings settings;  // no terrain: the sky alone behind the cloud
    settings.camera.position = {0.0f, 120.0f, 0.0f};  // host_engine's camera (samples/host_engine/ground.h)
    settings.camera.yawDegrees = 0.0f;
    settings.camera.pitchDegrees = 8.0f;
    settings.camera.fovYDegrees = 60.0f;
    if (withCloud) {  // the cloud of docs/integration.md's example (samples/host_engine/clouds_example.cpp)
      vkclouds::CloudDesc cumulus;
      cumulus.simulation.warmUpSteps = 60;
      cumulus.placement.center = {0.0f, 1400.0f, -3000.0f};
      cumulus.placement.size = {2400.0f, 1600.0f, 2400.0f};
      settings.clouds = {cumulus};
    }
    HeadlessTarget target(context(), {160, 90});
    sky_scene::SkyRenderer renderer(context(), settings, target.format());
    FrameRecorder recorder(context());
    renderer.drawFrame(recorder, target, settings.camera, 0.0);
    recorder.finish();
    return target.pixels();
  }
};

TEST_F(HostAgainstSkyScene, TheCloudIsWhereSkySceneDrawsIt) {
  const Coverage host = coverage(runHost("--frames 1 --clouds example", "host_example"), runHost("--frames 1 --clouds none", "host_none"));
  const Coverage sky = coverage(renderSky(true), renderSky(false));
  std::printf("cloud pixels: host %d at (%.2f, %.2f), sky_scene %d at (%.2f, %.2f)\n", host.pixels, host.x, host.y,
              sky.pixels, sky.x, sky.y);
  ASSERT_GT(sky.pixels, 400) << "the cloud covers a good part of the 160x90 image";
  EXPECT_NEAR(host.pixels, sky.pixels, 0.06 * sky.pixels);
  // The two light the cloud with different skies (host_engine's ambient is its own), so the faint rims that
  // pass the 12-step threshold differ: up to 1.5 pixels of centroid (a misplaced box moves it by tens).
  EXPECT_NEAR(host.x, sky.x, 1.5);
  EXPECT_NEAR(host.y, sky.y, 1.5);
}

}  // namespace
}  // namespace engine
