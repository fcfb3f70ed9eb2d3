// Temporal reprojection against marching every pixel every frame, on the sky
// scene at 160x90: a camera pan under a moving sun, a disocclusion (the
// terrain drops away from in front of the cloud), the same frames twice, and
// the flicker of a still view.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "engine/platform/headless_target.h"
#include "samples/sky_scene/sky_options.h"
#include "samples/sky_scene/sky_renderer.h"
#include "tests/support/gpu_test.h"

namespace engine {
namespace {

constexpr VkExtent2D kExtent{160, 90};

// Per pixel, the largest difference of the three colour channels (0-255).
std::vector<double> difference(const Rgba8Image& a, const Rgba8Image& b) {
  std::vector<double> d(std::size_t{a.width} * a.height);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int c = 0; c < 3; ++c) d[i] = std::max(d[i], std::abs(double(a.pixels[4 * i + c]) - double(b.pixels[4 * i + c])));
  return d;
}
double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p / 100.0 * static_cast<double>(v.size())))];
}

// How a frame's camera and sun change with the frame number.
using Motion = std::function<void(uint32_t frame, Camera& camera, Environment& environment)>;

class TemporalImageTest : public testing::GpuTest {
 protected:
  // Every frame of `frames` at 60 Hz with the given temporal setting (1: off), the clouds at half resolution or full
  // (by default half, whatever their size on screen: no budget of pixels marched at full resolution).
  std::vector<Rgba8Image> render(unsigned temporal, uint32_t frames, const Motion& motion, double renderScale = 0.5,
                                 double fullResolutionPixels = 0.0) {
    sky_scene::SceneSettings settings;
    settings.terrain = std::filesystem::path(VKCLOUDS_BINARY_DIR) / "bin" / "terrain.glb";
    settings.clouds = {sky_scene::defaultCloud()};
    if (cloudHeight_) settings.clouds[0].placement.center.y = *cloudHeight_;
    settings.clouds[0].simulation.dynamics = !frozen_;
    settings.quality.temporal = temporal;
    settings.quality.renderScale = renderScale;
    settings.quality.fullResolutionPixels = fullResolutionPixels;
    HeadlessTarget target(context(), kExtent);
    sky_scene::SkyRenderer renderer(context(), settings, target.format());
    FrameRecorder recorder(context());
    std::vector<Rgba8Image> images;
    for (uint32_t frame = 0; frame < frames; ++frame) {
      Camera camera = settings.camera;
      motion(frame, camera, renderer.settings().environment);
      renderer.drawFrame(recorder, target, camera, frame / 60.0);
      recorder.finish();
      images.push_back(target.pixels());
    }
    return images;
  }

  std::optional<float> cloudHeight_;  // the default cloud's centre, metres up (none: its own)
  bool frozen_ = false;               // the cloud as its warm-up left it: no CA step
};

// 15 degrees a second of pan, the sun 3 degrees a second (a day in two minutes).
const Motion kPanUnderAMovingSun = [](uint32_t frame, Camera& camera, Environment& environment) {
  camera.yawDegrees += 0.25f * static_cast<float>(frame);
  environment.sunAzimuthDegrees += 0.05f * static_cast<float>(frame);
};

TEST_F(TemporalImageTest, APanUnderAMovingSunStaysCloseToMarchingEveryPixel) {
  constexpr uint32_t kFrames = 40;  // the last 16 compared, after a warm-up of 24
  const std::vector<Rgba8Image> off = render(1, kFrames, kPanUnderAMovingSun);
  for (unsigned temporal : {4u, 16u}) {
    const std::vector<Rgba8Image> on = render(temporal, kFrames, kPanUnderAMovingSun);
    double worstMean = 0.0, worstTail = 0.0;
    for (uint32_t frame = 24; frame < kFrames; ++frame) {
      const std::vector<double> d = difference(on[frame], off[frame]);
      worstMean = std::max(worstMean, mean(d));
      worstTail = std::max(worstTail, percentile(d, 99.5));
    }
    std::printf("temporal 1/%u: worst frame's mean difference %.2f, 99.5th percentile %.0f (of 255)\n", temporal, worstMean, worstTail);
    // Measured 2026-12-24: 0.37 and 11 at 1/4, 0.98 and 30 at 1/16; 0.58 and 17, 1.30 and 38 when every fresh
    // sample took half of its history, which lags the CA's evolution (cloud_resolve.frag.glsl, freshWeight).
    EXPECT_LT(worstMean, temporal == 4 ? 0.5 : 1.2) << "temporal " << temporal;
    EXPECT_LT(worstTail, temporal == 4 ? 14.0 : 35.0) << "temporal " << temporal;
  }
}

// At full resolution the resolve draws onto the scene itself (no composite pass after it).
TEST_F(TemporalImageTest, AtFullResolutionTooAPanStaysClose) {
  constexpr uint32_t kFrames = 32;
  const std::vector<Rgba8Image> off = render(1, kFrames, kPanUnderAMovingSun, 1.0);
  for (unsigned temporal : {4u, 16u}) {
    const std::vector<Rgba8Image> on = render(temporal, kFrames, kPanUnderAMovingSun, 1.0);
    const std::vector<double> d = difference(on[kFrames - 1], off[kFrames - 1]);
    std::printf("full resolution, temporal 1/%u: mean difference %.2f, 99.5th percentile %.0f\n", temporal, mean(d),
                percentile(d, 99.5));
    // Measured 2026-12-25: 0.28 and 11 at 1/4, 0.72 and 25 at 1/16.
    EXPECT_LT(mean(d), temporal == 4 ? 0.4 : 1.0) << "temporal " << temporal;
    EXPECT_LT(percentile(d, 99.5), temporal == 4 ? 14.0 : 30.0) << "temporal " << temporal;
  }
}

TEST_F(TemporalImageTest, AtFullResolutionAFirstFrameIsTheMarchOfEveryPixel) {
  const Motion still = [](uint32_t, Camera&, Environment&) {};
  const Rgba8Image off = render(1, 1, still, 1.0).front(), on = render(16, 1, still, 1.0).front();
  const std::vector<double> d = difference(on, off);
  std::printf("full resolution, the first frame at 1/16 against marching every pixel: max difference %.0f, mean %.4f\n",
              *std::max_element(d.begin(), d.end()), mean(d));
  // Resolved through the history's 16-bit floats: at most a step of the 8-bit output apart.
  EXPECT_LE(*std::max_element(d.begin(), d.end()), 1.0);
}

// The preset's budget of pixels marched at full resolution, through a pan: at 160x90 the cloud's rectangle is within
// it, so every frame is the full-resolution march; with a budget below the rectangle, the half-resolution one.
TEST_F(TemporalImageTest, ACloudSmallOnScreenIsMarchedAtFullResolution) {
  constexpr uint32_t kFrames = 12;
  const double budget = vkclouds::Quality{}.fullResolutionPixels;
  const std::vector<Rgba8Image> full = render(4, kFrames, kPanUnderAMovingSun, 1.0), half = render(4, kFrames, kPanUnderAMovingSun);
  const std::vector<Rgba8Image> withinBudget = render(4, kFrames, kPanUnderAMovingSun, 0.5, budget);
  const std::vector<Rgba8Image> overBudget = render(4, kFrames, kPanUnderAMovingSun, 0.5, 100.0);
  ASSERT_NE(full.back().pixels, half.back().pixels);
  for (uint32_t frame = 0; frame < kFrames; ++frame) {
    EXPECT_EQ(withinBudget[frame].pixels, full[frame].pixels) << frame;
    EXPECT_EQ(overBudget[frame].pixels, half[frame].pixels) << frame;
  }
}

// Zooming in takes the cloud's rectangle over the budget: the frames before are the full-resolution march's, and the
// first one after marches every pixel at half resolution (a switch restarts the history, as a resize does).
TEST_F(TemporalImageTest, ACloudGrowingOverTheBudgetSwitchesToHalfResolutionAfresh) {
  constexpr uint32_t kZoom = 12, kFrames = 16;
  // The default cloud's rectangle at 160x90: 116 x 44 pixels; zoomed in, 160 x 40 (the screen's width, its top cut).
  constexpr double kBudget = 5500.0;
  const Motion zoomIn = [](uint32_t frame, Camera& camera, Environment&) {
    if (frame >= kZoom) camera.fovYDegrees = 30.0f;
  };
  const std::vector<Rgba8Image> switched = render(4, kFrames, zoomIn, 0.5, kBudget);
  const std::vector<Rgba8Image> full = render(4, kZoom, zoomIn, 1.0), marchedWhole = render(1, kFrames, zoomIn);
  for (uint32_t frame = 0; frame < kZoom; ++frame) EXPECT_EQ(switched[frame].pixels, full[frame].pixels) << frame;
  EXPECT_EQ(switched[kZoom].pixels, marchedWhole[kZoom].pixels) << "the first frame at half resolution";
  EXPECT_NE(switched[kZoom + 1].pixels, marchedWhole[kZoom + 1].pixels) << "then reprojected";
}

TEST_F(TemporalImageTest, NoGhostRemainsWhereTheTerrainUncoversTheCloud) {
  // Looking down, the mountains hide the cloud's base; from frame 24 on the camera looks up at once.
  const Motion tiltUp = [](uint32_t frame, Camera& camera, Environment&) { camera.pitchDegrees += frame < 24 ? -6.0f : 0.0f; };
  constexpr uint32_t kFrames = 24 + 2 * 16 + 1;
  const std::vector<Rgba8Image> off = render(1, kFrames, tiltUp);
  for (unsigned temporal : {4u, 16u}) {
    const std::vector<Rgba8Image> on = render(temporal, kFrames, tiltUp);
    // Two full patterns after the jump every pixel was marched twice: what history is left is clamped away.
    const std::vector<double> d = difference(on[24 + 2 * temporal], off[24 + 2 * temporal]);
    std::printf("temporal 1/%u, %u frames after the disocclusion: mean difference %.2f, 99.5th percentile %.0f, max %.0f\n",
                temporal, 2 * temporal, mean(d), percentile(d, 99.5), *std::max_element(d.begin(), d.end()));
    // Measured 2026-12-24: 0.22 and 5 at 1/4, 0.38 and 12 at 1/16 (0.32 and 9, 0.59 and 18 with a fixed half of
    // history for every fresh sample).
    EXPECT_LT(mean(d), temporal == 4 ? 0.3 : 0.5) << "temporal " << temporal;
    EXPECT_LT(percentile(d, 99.5), temporal == 4 ? 8.0 : 16.0) << "temporal " << temporal;
  }
}

TEST_F(TemporalImageTest, AfterFramesWithoutCloudsTheFirstFrameMarchesEveryPixel) {
  // Frames 8-10 look away from the cloud (it is culled: nothing is drawn, no history kept); frame 11 looks back.
  const Motion away = [](uint32_t frame, Camera& camera, Environment&) {
    if (frame >= 8 && frame <= 10) camera.yawDegrees += 180.0f;
  };
  const std::vector<Rgba8Image> off = render(1, 12, away), on = render(4, 12, away);
  EXPECT_NE(on[7].pixels, off[7].pixels) << "reprojected";
  EXPECT_EQ(on[11].pixels, off[11].pixels) << "marched whole, as without reprojection";
}

// The composite after a resolve gathers each texel's scene distance from the resolve's image instead of reading the
// host's depth: with the cloud low enough for the ground to cut across its base, the first frame, marched whole, is
// the picture without reprojection bit for bit.
TEST_F(TemporalImageTest, TheResolvedCompositeWeighsTheGroundsSilhouetteAsWithoutReprojection) {
  cloudHeight_ = 250.0f;
  const Motion still = [](uint32_t, Camera&, Environment&) {};
  const Rgba8Image off = render(1, 1, still).front(), on = render(4, 1, still).front();
  EXPECT_EQ(on.pixels, off.pixels);
}

// The default view cuts the cloud's tower at the screen's top edge. The top row lies beyond the outermost samples
// of the blocks (all below it), whose range says nothing of it; clamped to that range, its history flickered between
// itself and the sky beside the tower (measured 2026-12-25, the cloud frozen, at half resolution: a mean difference
// from marching every pixel of 3.34 of 255 on the top row against 0.36 on the 7 rows below it, a notch of sky in
// the tower's top; now 0.32 against 0.14).
TEST_F(TemporalImageTest, ACloudCutByTheScreensEdgeKeepsItsEdgeThere) {
  frozen_ = true;  // no CA evolution for the history to lag: what is left is the resolve's
  const Motion still = [](uint32_t, Camera&, Environment&) {};
  constexpr uint32_t kFrames = 24, kCompared = 8;
  const std::size_t row = kExtent.width;
  for (double renderScale : {0.5, 1.0}) {
    const std::vector<Rgba8Image> off = render(1, kFrames, still, renderScale), on = render(4, kFrames, still, renderScale);
    double top = 0.0, below = 0.0;
    for (uint32_t frame = kFrames - kCompared; frame < kFrames; ++frame) {
      const std::vector<double> d = difference(on[frame], off[frame]);
      top += mean(std::vector<double>(d.begin(), d.begin() + row)) / kCompared;
      below += mean(std::vector<double>(d.begin() + row, d.begin() + 8 * row)) / kCompared;
    }
    std::printf("render scale %.1f, temporal 1/4, the cloud cut by the top edge: mean difference from marching every pixel "
                "%.2f on the top row, %.2f on the 7 rows below\n", renderScale, top, below);
    ASSERT_GT(below, 0.05) << "the cloud reaches the top rows, marched with jitter";
    EXPECT_LT(top, 1.5 * below + 0.5) << "render scale " << renderScale;
  }
}

TEST_F(TemporalImageTest, TheSameFramesGiveTheSameImages) {
  const std::vector<Rgba8Image> first = render(4, 12, kPanUnderAMovingSun);
  const std::vector<Rgba8Image> second = render(4, 12, kPanUnderAMovingSun);
  for (std::size_t frame = 0; frame < first.size(); ++frame) EXPECT_EQ(first[frame].pixels, second[frame].pixels) << frame;
}

TEST_F(TemporalImageTest, AccumulationLowersTheFlickerOfAStillView) {
  const Motion still = [](uint32_t, Camera&, Environment&) {};
  auto flicker = [&](unsigned temporal) {
    const std::vector<Rgba8Image> frames = render(temporal, 40, still);
    double sum = 0.0;
    for (uint32_t frame = 25; frame < 40; ++frame) sum += mean(difference(frames[frame], frames[frame - 1]));
    return sum / 15.0;
  };
  const double off = flicker(1), on = flicker(4);
  std::printf("flicker of a still view (mean change a frame, of 255): off %.3f, temporal 1/4 %.3f\n", off, on);
  EXPECT_LT(on, off);
}

}  // namespace
}  // namespace engine
