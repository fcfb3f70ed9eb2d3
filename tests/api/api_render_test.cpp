// The raw path of the public API, as a host that is not our engine uses it:
// its own colour (UNORM) and depth images, its own layouts, its own depth
// convention. The clouds land on the same pixels whichever convention the
// host uses, the host's depth stops them, and misused targets are named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/barriers.h"
#include "engine/gpu/image.h"
#include "engine/gpu/transfer.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "tests/api/api_host.h"
#include "tests/support/gpu_test.h"
#include "vkclouds/vkclouds.h"

namespace {

using engine::testing::GpuTest;
using namespace api_test;

// The depth the view's projection gives a point `distance` metres straight ahead.
float depthAt(const vkclouds::View& view, float distance) {
  const glm::vec4 clip = glm::make_mat4(view.projection) * glm::vec4(0.0f, 0.0f, -distance, 1.0f);
  return clip.z / clip.w;
}

vkclouds::CloudDesc staticCloud() {
  vkclouds::CloudDesc cloud;
  cloud.isStatic = true;
  cloud.staticDensity = {12, 8, 12, std::vector<float>(12 * 8 * 12, 0.0f)};
  for (uint32_t z = 2; z < 10; ++z)
    for (uint32_t y = 2; y < 6; ++y)
      for (uint32_t x = 2; x < 10; ++x) cloud.staticDensity.values[(z * 8 + y) * 12 + x] = 0.8f;
  cloud.placement.center = {200.0f, 1300.0f, -2000.0f};
  cloud.placement.size = {900.0f, 400.0f, 900.0f};
  return cloud;
}

struct Coverage {
  int pixels = 0;
  glm::dvec2 centroid{0.0};
  std::vector<std::byte> image;  // the colour target, RGBA8
};

class ApiRenderTest : public GpuTest {
 protected:
  std::unique_ptr<vkclouds::Context> makeContext(uint32_t framesInFlight = 2, bool pushDescriptors = true,
                                                 PFN_vkGetInstanceProcAddr getInstanceProcAddr = vkGetInstanceProcAddr) {
    vkclouds::ContextDesc desc;
    desc.device = sky_scene::hostDeviceOf(context());
    desc.device.getInstanceProcAddr = getInstanceProcAddr;
    if (!pushDescriptors) desc.device.enabledExtensions.clear();  // as a host without VK_KHR_push_descriptor says
    desc.framesInFlight = framesInFlight;
    desc.quality.renderScale = 1.0;
    desc.quality.jitter = false;
    std::unique_ptr<vkclouds::Context> clouds;
    const vkclouds::Error error = vkclouds::Context::create(desc, clouds);
    EXPECT_TRUE(error.ok()) << error.message();
    return clouds;
  }

  // One frame into the host's images; the pixels that are not the sky's colour.
  Coverage render(vkclouds::Context& clouds, const vkclouds::View& view, float depthValue) {
    HostImages images(context());
    vkclouds::Error error;
    context().submitAndWait([&](VkCommandBuffer cmd) {
      images.clear(cmd, depthValue);
      error = clouds.record(cmd, view, images.targets());
    });
    EXPECT_TRUE(error.ok()) << error.message();
    const std::vector<std::byte> bytes = engine::readImage(context(), images.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    Coverage coverage;
    coverage.image = bytes;
    const auto sky = [](float c) { return static_cast<int>(std::lround(c * 255.0f)); };
    for (uint32_t y = 0; y < kHeight; ++y)
      for (uint32_t x = 0; x < kWidth; ++x) {
        const auto* p = reinterpret_cast<const uint8_t*>(bytes.data()) + (y * kWidth + x) * 4;
        int difference = 0;
        for (int c = 0; c < 3; ++c) difference += std::abs(int(p[c]) - sky(kSky.float32[c]));
        if (difference <= 6) continue;
        ++coverage.pixels;
        coverage.centroid += glm::dvec2(x + 0.5, y + 0.5);
      }
    if (coverage.pixels > 0) coverage.centroid /= coverage.pixels;
    return coverage;
  }
};

TEST_F(ApiRenderTest, TheCloudLandsOnTheSamePixelsWithEitherDepthConvention) {
  auto clouds = makeContext();
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds->addCloud(staticCloud(), id).ok());
  const vkclouds::View reversed = viewWith(vkclouds::DepthDirection::Reversed);
  const vkclouds::View standard = viewWith(vkclouds::DepthDirection::Standard);
  const Coverage a = render(*clouds, reversed, 0.0f);  // nothing drawn: the far plane at infinity
  const Coverage b = render(*clouds, standard, 1.0f);
  ASSERT_GT(a.pixels, 40) << "the cloud covers a good part of the image";
  EXPECT_NEAR(b.pixels, a.pixels, 0.03 * a.pixels);
  EXPECT_NEAR(b.centroid.x, a.centroid.x, 0.3);
  EXPECT_NEAR(b.centroid.y, a.centroid.y, 0.3);
}

TEST_F(ApiRenderTest, WithoutPushDescriptorsTheSameCloud) {
  const vkclouds::View view = viewWith(vkclouds::DepthDirection::Reversed);
  Coverage frames[2];
  for (bool push : {true, false}) {
    auto clouds = makeContext(2, push);
    vkclouds::CloudDesc cloud = staticCloud();
    vkclouds::CloudId id;
    ASSERT_TRUE(clouds->addCloud(cloud, id).ok());
    cloud.isStatic = false;  // and a simulated one, whose warm-up also binds sets (in a one-off submission)
    cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 16;
    cloud.simulation.warmUpSteps = 3;
    cloud.placement.center.x -= 600.0f;
    ASSERT_TRUE(clouds->addCloud(cloud, id).ok());
    for (int frame = 0; frame < 3; ++frame) {  // three frames over two slots: the pools are reused
      ASSERT_TRUE(clouds->update(0.2 * frame).ok());
      frames[push ? 0 : 1] = render(*clouds, view, 0.0f);
    }
  }
  ASSERT_GT(frames[0].pixels, 40);
  EXPECT_TRUE(frames[1].image == frames[0].image) << "the same image, bit for bit";
}

// The per-slice sweep (the paper's, kept as the baseline the rays are measured against) runs in a frame and
// lights the cloud as the rays do, within a slice's interpolation.
TEST_F(ApiRenderTest, ThePerSliceBaselineSweepLightsTheCloudAsTheRaysDo) {
  std::vector<float> light[2];
  uint32_t size[2][3] = {};
  for (int perSlice : {0, 1}) {
    auto clouds = makeContext();
    vkclouds::Quality quality = clouds->quality();
    quality.lightScale = 1.0;
    quality.lightSweep = perSlice ? vkclouds::LightSweep::PerSlice : vkclouds::LightSweep::Rays;
    ASSERT_TRUE(clouds->setQuality(quality).ok());
    vkclouds::CloudDesc cloud = staticCloud();
    cloud.optics.extinction = 0.005;  // 0.3 a cell: the two interpolations differ by a fraction of a cell's shadow
    vkclouds::CloudId id;
    ASSERT_TRUE(clouds->addCloud(cloud, id).ok());
    ASSERT_TRUE(clouds->update(0.0).ok());
    EXPECT_GT(render(*clouds, viewWith(vkclouds::DepthDirection::Reversed), 0.0f).pixels, 40);
    ASSERT_TRUE(clouds->readLightVolume(id, light[perSlice], size[perSlice]).ok());
  }
  ASSERT_EQ(light[0].size(), light[1].size());
  ASSERT_EQ(light[0].size(), std::size_t{12 * 8 * 12});
  double largest = 0.0, sum = 0.0, darkest = 1.0;
  for (std::size_t i = 0; i < light[0].size(); ++i) {
    const double difference = std::abs(light[1][i] - light[0][i]);
    largest = std::max(largest, difference);
    sum += difference;
    darkest = std::min({darkest, static_cast<double>(light[0][i]), static_cast<double>(light[1][i])});
  }
  EXPECT_LT(darkest, 0.5) << "the cloud shadows itself";
  EXPECT_GT(largest, 0.0) << "the per-slice sweep ran: it interpolates once a slice, the rays once";
  // Measured 0.08 and 0.013 on this blocky cloud; a light left unswept or not copied would be off by 0.5 and more.
  EXPECT_LT(largest, 0.15);
  EXPECT_LT(sum / static_cast<double>(light[0].size()), 0.03);
}

// A host's own dispatch: vkGetInstanceProcAddr and vkGetDeviceProcAddr that hand out the loader's commands,
// except vkCmdDraw, which counts its calls first (static: a Vulkan function pointer carries no user data).
struct CountingDispatch {
  static inline int draws = 0;
  static inline PFN_vkCmdDraw loaderDraw = nullptr;
  static inline PFN_vkGetDeviceProcAddr loaderGetDeviceProcAddr = nullptr;
  static void VKAPI_CALL draw(VkCommandBuffer cmd, uint32_t vertices, uint32_t instances, uint32_t firstVertex,
                              uint32_t firstInstance) {
    ++draws;
    loaderDraw(cmd, vertices, instances, firstVertex, firstInstance);
  }
  static PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddr(VkDevice device, const char* name) {
    if (std::strcmp(name, "vkCmdDraw") != 0) return loaderGetDeviceProcAddr(device, name);
    loaderDraw = reinterpret_cast<PFN_vkCmdDraw>(loaderGetDeviceProcAddr(device, name));
    return reinterpret_cast<PFN_vkVoidFunction>(draw);
  }
  static PFN_vkVoidFunction VKAPI_CALL getInstanceProcAddr(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") != 0) return vkGetInstanceProcAddr(instance, name);
    loaderGetDeviceProcAddr = reinterpret_cast<PFN_vkGetDeviceProcAddr>(vkGetInstanceProcAddr(instance, name));
    return reinterpret_cast<PFN_vkVoidFunction>(getDeviceProcAddr);
  }
};

// Without temporal reprojection, whose resolve and composite would add two draws a frame to the march's.
void marchEveryPixel(vkclouds::Context& clouds) {
  vkclouds::Quality quality = clouds.quality();
  quality.temporal = 1;
  ASSERT_TRUE(clouds.setQuality(quality).ok());
}

TEST_F(ApiRenderTest, EveryCommandGoesThroughTheHostsGetInstanceProcAddr) {
  auto clouds = makeContext(2, true, CountingDispatch::getInstanceProcAddr);
  marchEveryPixel(*clouds);
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds->addCloud(staticCloud(), id).ok());
  const vkclouds::View view = viewWith(vkclouds::DepthDirection::Reversed);
  CountingDispatch::draws = 0;
  ASSERT_GT(render(*clouds, view, 0.0f).pixels, 40);
  EXPECT_EQ(CountingDispatch::draws, 1) << "the full-resolution march: one draw for the one cloud, through the host's pointer";
  render(*clouds, view, 0.0f);
  EXPECT_EQ(CountingDispatch::draws, 2);
}

TEST_F(ApiRenderTest, InterpenetratingCloudsAreMarchedInOneDrawAndCloudsApartInOneEach) {
  auto clouds = makeContext(2, true, CountingDispatch::getInstanceProcAddr);
  marchEveryPixel(*clouds);
  vkclouds::CloudId first, second;
  ASSERT_TRUE(clouds->addCloud(staticCloud(), first).ok());
  vkclouds::CloudDesc through = staticCloud();
  through.placement.center.x += 300.0f;  // the boxes share a third of their width
  ASSERT_TRUE(clouds->addCloud(through, second).ok());
  const vkclouds::View view = viewWith(vkclouds::DepthDirection::Reversed);
  CountingDispatch::draws = 0;
  ASSERT_GT(render(*clouds, view, 0.0f).pixels, 40);
  EXPECT_EQ(CountingDispatch::draws, 1) << "one cluster, one march";
  through.placement.center.x += 1500.0f;  // now apart
  ASSERT_TRUE(clouds->setPlacement(second, through.placement).ok());
  render(*clouds, view, 0.0f);
  EXPECT_EQ(CountingDispatch::draws, 3) << "two boxes apart, two marches";
}

// Clouds a few pixels across are marched in one draw from their coarse copies (Quality::tinyCloudPixels), from the
// frame their copies are made, and look as each marched from its own images does.
TEST_F(ApiRenderTest, TinyCloudsAreMarchedInOneDrawAndLookAsEachMarchedAlone) {
  constexpr int kClouds = 6;
  Coverage frames[2];
  int draws[2] = {0, 0};
  for (int tiny = 0; tiny < 2; ++tiny) {
    auto clouds = makeContext(2, true, CountingDispatch::getInstanceProcAddr);
    vkclouds::Quality quality = clouds->quality();
    quality.temporal = 1;
    quality.tinyCloudPixels = tiny ? 16.0 : 0.0;
    ASSERT_TRUE(clouds->setQuality(quality).ok());
    for (int k = 0; k < kClouds; ++k) {
      vkclouds::CloudDesc cloud = staticCloud();
      // A smooth blob, as clouds are (a coarse copy blurs a hard edge), thin and dense by turns: a copy of another
      // cloud's density or light would show.
      for (uint32_t z = 0; z < 12; ++z)
        for (uint32_t y = 0; y < 8; ++y)
          for (uint32_t x = 0; x < 12; ++x) {
            const glm::vec3 p = (glm::vec3(x, y, z) + 0.5f) / glm::vec3(12.0f, 8.0f, 12.0f) - 0.5f;
            cloud.staticDensity.values[(z * 8 + y) * 12 + x] =
                (k % 2 == 0 ? 0.1f : 1.0f) * std::exp(-glm::dot(p, p) / 0.06f);
          }
      cloud.placement.center = {-1800.0f + 700.0f * static_cast<float>(k), 1300.0f + 60.0f * static_cast<float>(k),
                                -4000.0f - 400.0f * static_cast<float>(k)};
      cloud.placement.size = {500.0f, 250.0f, 500.0f};
      vkclouds::CloudId id;
      ASSERT_TRUE(clouds->addCloud(cloud, id).ok());
    }
    const vkclouds::View view = viewWith(vkclouds::DepthDirection::Reversed);
    CountingDispatch::draws = 0;
    frames[tiny] = render(*clouds, view, 0.0f);
    draws[tiny] = CountingDispatch::draws;
    EXPECT_EQ(clouds->lastFrameStats().tinyClouds, tiny ? static_cast<uint32_t>(kClouds) : 0u);
  }
  EXPECT_EQ(draws[0], kClouds) << "a draw a cloud";
  EXPECT_EQ(draws[1], 1) << "one draw for all the tiny clouds";
  ASSERT_GT(frames[0].pixels, 4 * kClouds) << "every cloud covers a few pixels";
  EXPECT_NEAR(frames[1].pixels, frames[0].pixels, 0.1 * frames[0].pixels);
  // Over the pixels either image has cloud in: the coarse copies' march against the clouds' own.
  double sum = 0.0;
  int worst = 0, covered = 0;
  for (std::size_t p = 0; p < frames[0].image.size() / 4; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(static_cast<int>(frames[0].image[p * 4 + c]) - static_cast<int>(frames[1].image[p * 4 + c])));
    if (d == 0) continue;
    ++covered;
    sum += d;
    worst = std::max(worst, d);
  }
  std::printf("tiny clouds: %d cloud pixels, %d differ, mean %.2f / 255 over the cloud pixels, worst %d\n", frames[0].pixels,
              covered, sum / frames[0].pixels, worst);
  EXPECT_LT(sum / frames[0].pixels, 4.0) << "measured 3.1 (2026-12-24)";
  EXPECT_LE(worst, 10) << "no cloud pops when it becomes tiny: measured 7";
}

TEST_F(ApiRenderTest, TheHostsDepthHidesTheCloudInEitherConvention) {
  auto clouds = makeContext();
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds->addCloud(staticCloud(), id).ok());
  for (vkclouds::DepthDirection direction : {vkclouds::DepthDirection::Reversed, vkclouds::DepthDirection::Standard}) {
    const vkclouds::View view = viewWith(direction);
    EXPECT_EQ(render(*clouds, view, depthAt(view, 500.0f)).pixels, 0) << "a wall 500 m away hides the cloud 2 km away";
    EXPECT_GT(render(*clouds, view, depthAt(view, 8000.0f)).pixels, 40) << "a wall 8 km away does not";
  }
}

TEST_F(ApiRenderTest, ARemovedCloudIsFreedAfterFramesInFlightMoreFrames) {
  auto clouds = makeContext(2);
  const vkclouds::View view = viewWith(vkclouds::DepthDirection::Reversed);
  const uint64_t before = clouds->memory().deviceBytes;
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds->addCloud(staticCloud(), id).ok());
  render(*clouds, view, 0.0f);
  const uint64_t withCloud = clouds->memory().deviceBytes;
  ASSERT_TRUE(clouds->removeCloud(id).ok());
  render(*clouds, view, 0.0f);
  EXPECT_GE(clouds->memory().deviceBytes, withCloud - (withCloud - before) / 2) << "one frame later it may be in flight";
  render(*clouds, view, 0.0f);
  EXPECT_LT(clouds->memory().deviceBytes, withCloud) << "two frames later it is gone";
}

TEST_F(ApiRenderTest, MisusedTargetsAreNamed) {
  auto clouds = makeContext();
  const vkclouds::View view = viewWith(vkclouds::DepthDirection::Reversed);
  HostImages images(context());
  vkclouds::Targets targets = images.targets();
  auto recordWith = [&](const vkclouds::Targets& t, const vkclouds::View& v) {
    vkclouds::Error error;
    context().submitAndWait([&](VkCommandBuffer cmd) {
      images.clear(cmd, 0.0f);
      error = clouds->record(cmd, v, t);  // rejected before it records anything
    });
    return error;
  };
  vkclouds::Targets t = targets;
  t.color.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  vkclouds::Error error = recordWith(t, view);
  EXPECT_EQ(error.code, vkclouds::ErrorCode::InvalidArgument);
  EXPECT_NE(error.what.find("COLOR_ATTACHMENT"), std::string::npos) << error.message();
  t = targets;
  t.depth.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  EXPECT_NE(recordWith(t, view).what.find("SAMPLED"), std::string::npos);
  t = targets;
  t.color.format = VK_FORMAT_R8G8B8A8_UINT;  // integer formats do not blend
  error = recordWith(t, view);
  EXPECT_EQ(error.code, vkclouds::ErrorCode::InvalidUsage);
  EXPECT_NE(error.what.find("cannot be blended"), std::string::npos) << error.message();
  t = targets;
  t.depth.width = kWidth / 2;
  EXPECT_NE(recordWith(t, view).what.find("differ in size"), std::string::npos);
  t = targets;
  t.depth.layoutAfter = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;  // the image is no depth attachment
  error = recordWith(t, view);
  EXPECT_EQ(error.code, vkclouds::ErrorCode::InvalidUsage);
  EXPECT_NE(error.what.find("layoutAfter"), std::string::npos) << error.message();
  EXPECT_NE(error.what.find("DEPTH_STENCIL_ATTACHMENT"), std::string::npos) << error.message();
  t = targets;
  t.depth.format = kColorFormat;
  EXPECT_NE(recordWith(t, view).what.find("not a depth format"), std::string::npos);
  vkclouds::View wrong = view;
  wrong.depth = vkclouds::DepthDirection::Standard;  // the projection is reversed
  EXPECT_NE(recordWith(targets, wrong).what.find("does not run as view.depth says"), std::string::npos);
  vkclouds::View orthographic = view;
  const glm::mat4 box = glm::orthoRH_ZO(-100.0f, 100.0f, -100.0f, 100.0f, 1.0f, 1000.0f);
  std::copy_n(glm::value_ptr(box), 16, orthographic.projection);
  orthographic.depth = vkclouds::DepthDirection::Standard;
  EXPECT_NE(recordWith(targets, orthographic).what.find("must be a perspective one"), std::string::npos);
  error = vkclouds::Error{};
  context().submitAndWait([&](VkCommandBuffer) { error = clouds->record(VK_NULL_HANDLE, view, targets); });
  EXPECT_NE(error.what.find("command buffer is null"), std::string::npos) << error.message();
}

}  // namespace
