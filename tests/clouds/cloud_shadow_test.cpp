// The clouds' shadow map through the public API: every texel is the light the
// CPU reference's light volume holds where that texel's ray towards the sun
// leaves the cloud's box (1 where it meets no cloud), and the shadow moves with
// the cloud.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include <glm/gtc/type_ptr.hpp>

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
    vkclouds::ContextDesc desc;
    desc.device = sky_scene::hostDeviceOf(context());
    desc.quality.shadowMapSize = 128;
    desc.quality.shadowDistance = 6000.0;
    ASSERT_TRUE(vkclouds::Context::create(desc, clouds_).ok());
    images_ = std::make_unique<api_test::HostImages>(context());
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

  // The CPU reference: the light volume of the same density, sun and optics.
  const GridSize grid{kGrid, kGrid, kGrid};
  const GridSize lightGrid = lightGridSize(grid, 0.5);  // the default quality's light scale
  Scattering scattering;
  scattering.extinction = cloud.optics.extinction;
  scattering.albedo = cloud.optics.albedo;
  scattering.forwardSolidAngle = cloud.optics.forwardSolidAngle;
  const glm::dvec3 boxSize(cloud.placement.size.x, cloud.placement.size.y, cloud.placement.size.z);
  const glm::dvec3 boxMin = glm::dvec3(cloud.placement.center.x, cloud.placement.center.y, cloud.placement.center.z) - 0.5 * boxSize;
  const std::vector<double> light = lightVolumeCpu(cloud.staticDensity.values, grid, lightGrid, boxSize, sun, scattering);

  double worst = 0.0, darkest = 1.0;
  int shadowed = 0;
  for (uint32_t j = 0; j < shadow.size; ++j)
    for (uint32_t i = 0; i < shadow.size; ++i) {
      const glm::dvec3 p = texelPoint(shadow.worldToMap, i, j, shadow.size);
      double near = -std::numeric_limits<double>::infinity(), far = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        const double t0 = (boxMin[a] - p[a]) / sun[a], t1 = (boxMin[a] + boxSize[a] - p[a]) / sun[a];
        near = std::max(near, std::min(t0, t1));
        far = std::min(far, std::max(t0, t1));
      }
      const double expected = far > near ? sampleLight(light, lightGrid, (p + near * sun - boxMin) / boxSize) : 1.0;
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

}  // namespace
}  // namespace clouds
