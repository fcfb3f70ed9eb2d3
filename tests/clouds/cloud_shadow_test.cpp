// The clouds' shadow map through the public API: every texel is the light the
// CPU reference's light volume holds where that texel's ray towards the sun
// leaves the cloud's box (1 where it meets no cloud), and the shadow moves with
// the cloud.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/transfer.h"
#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/render/raymarch_cpu.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "tests/api/api_host.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

using engine::testing::GpuTest;

constexpr uint32_t kGrid = 12;

vkclouds::CloudDesc staticBlob() {
  vkclouds::CloudDesc cloud;
  cloud.isStatic = true;
  cloud.staticDensity = {kGrid, kGrid, kGrid, std::vector<float>(kGrid * kGrid * kGrid)};
  for (uint32_t z = 0; z < kGrid; ++z)
    for (uint32_t y = 0; y < kGrid; ++y)
      for (uint32_t x = 0; x < kGrid; ++x) {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / double(kGrid) - 0.5;
        cloud.staticDensity.values[(z * kGrid + y) * kGrid + x] = static_cast<float>(std::exp(-glm::dot(p, p) / 0.05));
      }
  cloud.placement.center = {0.0f, 1500.0f, -1500.0f};
  cloud.placement.size = {800.0f, 600.0f, 800.0f};
  cloud.placement.velocity = {20.0f, 0.0f, 0.0f};
  cloud.optics.extinction = 0.03;
  return cloud;
}

struct Shadow {
  std::vector<float> values;
  uint32_t size = 0;
  glm::dmat4 worldToMap{1.0};
};

class CloudShadowTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    makeContext(true);
    images_ = std::make_unique<api_test::HostImages>(context());
  }
  // A fresh context: full resolution, no jitter (images compare bit for bit), a 6 km shadow map.
  void makeContext(bool interCloudShadows) {
    clouds_.reset();
    vkclouds::ContextDesc desc;
    desc.device = sky_scene::hostDeviceOf(context());
    desc.quality.shadowMapSize = 128;
    desc.quality.shadowDistance = 6000.0;
    desc.quality.renderScale = 1.0;
    desc.quality.jitter = false;
    desc.quality.interCloudShadows = interCloudShadows;
    ASSERT_TRUE(vkclouds::Context::create(desc, clouds_).ok());
  }
  vkclouds::CloudId add(const vkclouds::CloudDesc& cloud) {
    vkclouds::CloudId id;
    EXPECT_TRUE(clouds_->addCloud(cloud, id).ok());
    return id;
  }
  void TearDown() override {
    clouds_.reset();
    images_.reset();
    GpuTest::TearDown();
  }

  // One frame at `seconds`: the shadow map, then the clouds, as a host records them.
  Shadow frame(double seconds, const vkclouds::View& view) {
    EXPECT_TRUE(clouds_->update(seconds).ok());
    vkclouds::ShadowMap map;
    context().submitAndWait([&](VkCommandBuffer cmd) {
      images_->clear(cmd, 0.0f);
      EXPECT_TRUE(clouds_->recordShadows(cmd, view, map).ok());
      EXPECT_TRUE(clouds_->record(cmd, view, images_->targets()).ok());
    });
    Shadow shadow;
    EXPECT_TRUE(clouds_->readShadowMap(shadow.values, shadow.size).ok());
    EXPECT_EQ(shadow.size, map.size);
    shadow.worldToMap = glm::dmat4(glm::make_mat4(map.worldToMap));
    return shadow;
  }

  std::unique_ptr<vkclouds::Context> clouds_;
  std::unique_ptr<api_test::HostImages> images_;
};

// The CPU reference of a static cloud's light volume (at the default quality's light scale) and its box.
struct CpuLight {
  glm::dvec3 boxMin{0.0}, boxSize{0.0};
  GridSize grid;
  std::vector<double> light;

  // The light where the ray p + t sun leaves the box on the ground side (its smaller t); none if it misses the box.
  std::optional<double> groundSide(const glm::dvec3& p, const glm::dvec3& sun) const {
    double near = -std::numeric_limits<double>::infinity(), far = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double t0 = (boxMin[a] - p[a]) / sun[a], t1 = (boxMin[a] + boxSize[a] - p[a]) / sun[a];
      near = std::max(near, std::min(t0, t1));
      far = std::min(far, std::max(t0, t1));
    }
    if (!(far > near)) return std::nullopt;
    return sampleLight(light, grid, (p + near * sun - boxMin) / boxSize);
  }
  // The world point of light cell q (cell centres at integers).
  glm::dvec3 world(const glm::dvec3& q) const { return boxMin + (q + 0.5) / glm::dvec3(grid.x, grid.y, grid.z) * boxSize; }
};

CpuLight cpuLight(const vkclouds::CloudDesc& cloud, const glm::dvec3& sun, const SunlitFunction& sunlit = fullSun) {
  CpuLight cpu;
  const GridSize density{cloud.staticDensity.gridX, cloud.staticDensity.gridY, cloud.staticDensity.gridZ};
  cpu.grid = lightGridSize(density, 0.5);
  cpu.boxSize = glm::dvec3(cloud.placement.size.x, cloud.placement.size.y, cloud.placement.size.z);
  cpu.boxMin = glm::dvec3(cloud.placement.center.x, cloud.placement.center.y, cloud.placement.center.z) - 0.5 * cpu.boxSize;
  Scattering scattering;
  scattering.extinction = cloud.optics.extinction;
  scattering.albedo = cloud.optics.albedo;
  scattering.forwardSolidAngle = cloud.optics.forwardSolidAngle;
  cpu.light = lightVolumeCpu(cloud.staticDensity.values, density, cpu.grid, cpu.boxSize, sun, scattering, sunlit);
  return cpu;
}

// A point of texel (i, j)'s ray: the map's rows are U / S and V / S for axes U, V perpendicular to the sun.
glm::dvec3 texelPoint(const glm::dmat4& m, uint32_t i, uint32_t j, uint32_t size) {
  const glm::dvec3 rowU(m[0][0], m[1][0], m[2][0]), rowV(m[0][1], m[1][1], m[2][1]);
  const double u = (i + 0.5) / size - m[3][0], v = (j + 0.5) / size - m[3][1];
  return u * rowU / glm::dot(rowU, rowU) + v * rowV / glm::dot(rowV, rowV);
}

TEST_F(CloudShadowTest, EachTexelIsTheCpuLightLeavingTheCloudTowardsTheGround) {
  vkclouds::CloudId id;
  const vkclouds::CloudDesc cloud = staticBlob();
  ASSERT_TRUE(clouds_->addCloud(cloud, id).ok());
  vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));
  view.sunDirection = {static_cast<float>(sun.x), static_cast<float>(sun.y), static_cast<float>(sun.z)};  // unit
  const Shadow shadow = frame(0.0, view);

  const CpuLight cpu = cpuLight(cloud, sun);  // the same density, sun and optics

  double worst = 0.0, darkest = 1.0;
  int shadowed = 0;
  for (uint32_t j = 0; j < shadow.size; ++j)
    for (uint32_t i = 0; i < shadow.size; ++i) {
      const double expected = cpu.groundSide(texelPoint(shadow.worldToMap, i, j, shadow.size), sun).value_or(1.0);
      const double actual = shadow.values[j * shadow.size + i];
      worst = std::max(worst, std::abs(actual - expected));
      darkest = std::min(darkest, actual);
      shadowed += expected < 0.99;
    }
  std::printf("shadow map %u^2: %d texels under the cloud, darkest %.3f, worst difference from the CPU light %.4f\n",
              shadow.size, shadowed, darkest, worst);
  EXPECT_GT(shadowed, 100) << "the cloud's shadow covers part of the map";
  EXPECT_LT(darkest, 0.8) << "and darkens it";
  EXPECT_LT(worst, 0.01) << "within 0.01 of the CPU reference everywhere (1 where no cloud is)";
}

TEST_F(CloudShadowTest, TheShadowMovesWithTheCloud) {
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds_->addCloud(staticBlob(), id).ok());
  const vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  auto centroid = [](const Shadow& s) {
    glm::dvec3 sum(0.0);  // weighted by the light the cloud takes away
    for (uint32_t j = 0; j < s.size; ++j)
      for (uint32_t i = 0; i < s.size; ++i) {
        const double w = 1.0 - s.values[j * s.size + i];
        sum += w * texelPoint(s.worldToMap, i, j, s.size);
      }
    return sum;
  };
  auto weight = [](const Shadow& s) {
    double w = 0.0;
    for (float v : s.values) w += 1.0 - v;
    return w;
  };
  const Shadow before = frame(0.0, view), after = frame(10.0, view);  // 200 m east
  const glm::dvec3 moved = centroid(after) / weight(after) - centroid(before) / weight(before);
  EXPECT_NEAR(weight(after), weight(before), 0.02 * weight(before)) << "the same shadow";
  // The map's points lie in the plane through the camera across the sun: a 200 m drift along x moves the
  // shadow by the drift's part across the sun.
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));
  const glm::dvec3 drift(200.0, 0.0, 0.0), across = drift - glm::dot(drift, sun) * sun;
  EXPECT_NEAR(moved.x, across.x, 20.0);
  EXPECT_NEAR(moved.z, across.z, 20.0);
}

// A host may draw only the shadows some frames: each recordShadows then ends the frame the last one began.
TEST_F(CloudShadowTest, ShadowsAloneStillStepTheCloudsAndFreeWhatWasRemoved) {
  vkclouds::CloudDesc cloud;
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 16;
  cloud.placement = staticBlob().placement;
  vkclouds::CloudId id, removed;
  ASSERT_TRUE(clouds_->addCloud(cloud, id).ok());
  ASSERT_TRUE(clouds_->addCloud(cloud, removed).ok());
  const vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed);
  auto shadowsOnly = [&](double seconds) {
    EXPECT_TRUE(clouds_->update(seconds).ok());
    vkclouds::ShadowMap map;
    context().submitAndWait([&](VkCommandBuffer cmd) { EXPECT_TRUE(clouds_->recordShadows(cmd, view, map).ok()); });
  };
  shadowsOnly(0.0);
  const uint64_t withBoth = clouds_->memory().deviceBytes;
  ASSERT_TRUE(clouds_->removeCloud(removed).ok());
  for (int f = 1; f <= 30; ++f) shadowsOnly(f / 30.0);
  vkclouds::CloudStatus status;
  ASSERT_TRUE(clouds_->cloudStatus(id, status).ok());
  EXPECT_GE(status.steps, 8u) << "a second at 10 steps a second";
  EXPECT_LT(clouds_->memory().deviceBytes, withBoth) << "the removed cloud was freed";
}

const glm::dvec3 kSun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));

// Two blobs, the lower `z` metres north, the upper 900 m above it towards the sun: its shadow covers the lower.
std::pair<vkclouds::CloudDesc, vkclouds::CloudDesc> stack(float z) {
  vkclouds::CloudDesc upper = staticBlob(), lower = staticBlob();
  lower.placement.center = {0.0f, 1500.0f, z};
  const glm::vec3 above = glm::vec3(0.0f, 1500.0f, z) + glm::vec3(900.0 / kSun.y * kSun);
  upper.placement.center = {above.x, above.y, above.z};
  upper.placement.size = {1200.0f, 600.0f, 1200.0f};  // wider: its shadow covers the lower one
  return {upper, lower};
}

vkclouds::View viewWithSun(const glm::dvec3& sun, glm::vec3 forward = {0.0f, 0.1f, -1.0f}) {
  vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed, forward);
  view.sunDirection = {static_cast<float>(sun.x), static_cast<float>(sun.y), static_cast<float>(sun.z)};
  return view;
}

// With inter-cloud shadows the lower cloud's light holds the upper one's shadow, and the map under both takes
// the least of the two lights (not their product, which would count the upper one's shadow twice; the lower
// one's can be the brighter where its sweep blends the rays beside a dark core); without, each cloud passes
// its own share and the map multiplies them. Each mode matches its CPU reference.
TEST_F(CloudShadowTest, UnderTwoCloudsTheShadowCountsEachCloudOnce) {
  const glm::dvec3 sun = kSun;
  const auto [upper, lower] = stack(-1500.0f);
  const CpuLight cpuUpper = cpuLight(upper, sun), cpuLower = cpuLight(lower, sun);
  const CpuLight cpuShadowedLower = cpuLight(lower, sun, [&](const glm::dvec3& q) {
    return cpuUpper.groundSide(cpuLower.world(q), sun).value_or(1.0);
  });
  for (bool interCloud : {true, false}) {
    makeContext(interCloud);
    add(upper);
    add(lower);
    const Shadow shadow = frame(0.0, viewWithSun(sun, {0.0f, 0.7f, -1.0f}));  // both in view (a culled cloud never lit casts none)
    EXPECT_EQ(clouds_->lastFrameStats().shadowedLights, interCloud ? 1u : 0u) << "the lower cloud's light reads the upper's shadow";
    double worst = 0.0, sum = 0.0;
    int underBoth = 0;
    for (uint32_t j = 0; j < shadow.size; ++j)
      for (uint32_t i = 0; i < shadow.size; ++i) {
        const glm::dvec3 p = texelPoint(shadow.worldToMap, i, j, shadow.size);
        const std::optional<double> above = cpuUpper.groundSide(p, sun);
        const double expected = interCloud ? std::min(cpuShadowedLower.groundSide(p, sun).value_or(1.0), above.value_or(1.0))
                                           : cpuLower.groundSide(p, sun).value_or(1.0) * above.value_or(1.0);
        const double error = std::abs(shadow.values[j * shadow.size + i] - expected);
        worst = std::max(worst, error);
        sum += error;
        underBoth += above.value_or(1.0) < 0.9 && cpuLower.groundSide(p, sun).value_or(1.0) < 0.9;
      }
    const double mean = sum / (shadow.size * shadow.size);
    std::printf("inter-cloud shadows %s: %d texels under both clouds, mean difference from the CPU %.5f, worst %.4f\n",
                interCloud ? "on" : "off", underBoth, mean, worst);
    EXPECT_GT(underBoth, 50) << "the shadows overlap";
    EXPECT_LT(mean, 2e-3);
    EXPECT_LT(worst, interCloud ? 0.03 : 0.01) << "on: the sunlit map's texels are half a light cell";
  }
}

// The lower cloud, in the upper one's shadow, is darker with inter-cloud shadows; the upper one is unchanged, bit for bit.
TEST_F(CloudShadowTest, InterCloudShadowsDarkenTheShadowedCloudOnly) {
  const vkclouds::View view = viewWithSun(kSun);
  const auto [upper, lower] = stack(-4000.0f);
  auto render = [&](bool interCloud, bool withUpper, bool withLower) {
    makeContext(interCloud);
    if (withUpper) add(upper);
    if (withLower) add(lower);
    frame(0.0, view);
    return engine::readImage(context(), images_->color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  };
  const std::vector<std::byte> sky = render(true, false, false), upperAlone = render(true, true, false),
                               lowerAlone = render(true, false, true);
  const std::vector<std::byte> on = render(true, true, true), off = render(false, true, true);
  auto luminance = [](const std::vector<std::byte>& image, std::size_t p) {
    return int(image[p * 4]) + int(image[p * 4 + 1]) + int(image[p * 4 + 2]);
  };
  auto covers = [&](const std::vector<std::byte>& alone, std::size_t p) { return luminance(alone, p) != luminance(sky, p); };
  int upperPixels = 0, lowerPixels = 0, brighter = 0;
  double darkening = 0.0, lowerOff = 0.0;  // sums of luminance over the lower cloud's pixels
  for (std::size_t p = 0; p < on.size() / 4; ++p) {
    const bool u = covers(upperAlone, p), l = covers(lowerAlone, p);
    if (u && !l) {
      ++upperPixels;
      for (int c = 0; c < 4; ++c) ASSERT_EQ(on[p * 4 + c], off[p * 4 + c]) << "pixel " << p << ": the upper cloud changed";
    } else if (l && !u) {
      ++lowerPixels;
      darkening += luminance(off, p) - luminance(on, p);
      lowerOff += luminance(off, p);
      brighter += luminance(on, p) > luminance(off, p);
    }
  }
  std::printf("upper cloud %d pixels (unchanged), lower cloud %d pixels: %.0f%% darker with inter-cloud shadows\n",
              upperPixels, lowerPixels, 100.0 * darkening / std::max(1.0, lowerOff));
  EXPECT_GT(upperPixels, 20);
  EXPECT_GT(lowerPixels, 20);
  EXPECT_EQ(brighter, 0) << "a shadow only takes light away";
  EXPECT_GT(darkening, 0.05 * lowerOff) << "the lower cloud is markedly darker";
}

}  // namespace
}  // namespace clouds
