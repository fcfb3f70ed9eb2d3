#pragma once
// The clouds' shadow tests' host: a context with a small shadow map, frames
// recorded as a host records them (shadow map, then clouds), and the CPU
// reference of a static cloud's light.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/render/raymarch_cpu.h"
#include "samples/sky_scene/clouds_adapter.h"
#include "tests/api/api_host.h"
#include "tests/support/gpu_test.h"

namespace clouds::testing {

using engine::testing::GpuTest;


constexpr uint32_t kGrid = 12;

inline vkclouds::CloudDesc staticBlob() {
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
  void makeContext(bool interCloudShadows, uint32_t lightUpdateFrames = 1) {
    clouds_.reset();
    vkclouds::ContextDesc desc;
    desc.device = sky_scene::hostDeviceOf(context());
    desc.quality.shadowMapSize = 128;
    desc.quality.shadowDistance = 6000.0;
    desc.quality.renderScale = 1.0;
    desc.quality.jitter = false;
    desc.quality.interCloudShadows = interCloudShadows;
    desc.quality.lightUpdateFrames = lightUpdateFrames;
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

// The optics the light volume uses (the rest of Scattering at its defaults, as the module's conversion leaves them).
inline Scattering cpuScattering(const vkclouds::CloudDesc& cloud) {
  Scattering scattering;
  scattering.extinction = cloud.optics.extinction;
  scattering.albedo = cloud.optics.albedo;
  scattering.forwardSolidAngle = cloud.optics.forwardSolidAngle;
  return scattering;
}

inline CpuLight cpuLight(const vkclouds::CloudDesc& cloud, const glm::dvec3& sun, const SunlitFunction& sunlit = fullSun) {
  CpuLight cpu;
  const GridSize density{cloud.staticDensity.gridX, cloud.staticDensity.gridY, cloud.staticDensity.gridZ};
  cpu.grid = lightGridSize(density, 0.5);
  cpu.boxSize = glm::dvec3(cloud.placement.size.x, cloud.placement.size.y, cloud.placement.size.z);
  cpu.boxMin = glm::dvec3(cloud.placement.center.x, cloud.placement.center.y, cloud.placement.center.z) - 0.5 * cpu.boxSize;
  cpu.light = lightVolumeCpu(cloud.staticDensity.values, density, cpu.grid, cpu.boxSize, sun, cpuScattering(cloud), sunlit);
  return cpu;
}

// A point of texel (i, j)'s ray: the map's rows are U / S and V / S for axes U, V perpendicular to the sun.
inline glm::dvec3 texelPoint(const glm::dmat4& m, uint32_t i, uint32_t j, uint32_t size) {
  const glm::dvec3 rowU(m[0][0], m[1][0], m[2][0]), rowV(m[0][1], m[1][1], m[2][1]);
  const double u = (i + 0.5) / size - m[3][0], v = (j + 0.5) / size - m[3][1];
  return u * rowU / glm::dot(rowU, rowU) + v * rowV / glm::dot(rowV, rowV);
}

const glm::dvec3 kSun = glm::normalize(glm::dvec3(0.3, 0.8, 0.2));

// A shadow map against the CPU light of one cloud (1 off its shadow).
struct ShadowAgainstCpu {
  double worst = 0.0;   // the largest difference
  double darkest = 1.0;
  int shadowed = 0;     // texels the CPU light darkens below 0.99
};
inline ShadowAgainstCpu compareWithCpu(const Shadow& shadow, const CpuLight& cpu, const glm::dvec3& sun) {
  ShadowAgainstCpu result;
  for (uint32_t j = 0; j < shadow.size; ++j)
    for (uint32_t i = 0; i < shadow.size; ++i) {
      const double expected = cpu.groundSide(texelPoint(shadow.worldToMap, i, j, shadow.size), sun).value_or(1.0);
      const double actual = shadow.values[j * shadow.size + i];
      result.worst = std::max(result.worst, std::abs(actual - expected));
      result.darkest = std::min(result.darkest, actual);
      result.shadowed += expected < 0.99;
    }
  return result;
}

// `cloud` moved `rise` metres up (down where negative) along the ray towards the sun.
inline vkclouds::CloudDesc alongTheSun(vkclouds::CloudDesc cloud, double rise) {
  const vkclouds::Vec3 c = cloud.placement.center;
  const glm::vec3 moved = glm::vec3(c.x, c.y, c.z) + glm::vec3(rise / kSun.y * kSun);
  cloud.placement.center = {moved.x, moved.y, moved.z};
  return cloud;
}

// Two blobs, the lower `z` metres north, the upper 900 m above it towards the sun: its shadow covers the lower.
inline std::pair<vkclouds::CloudDesc, vkclouds::CloudDesc> stack(float z) {
  vkclouds::CloudDesc lower = staticBlob();
  lower.placement.center = {0.0f, 1500.0f, z};
  vkclouds::CloudDesc upper = alongTheSun(lower, 900.0);
  upper.placement.size = {1200.0f, 600.0f, 1200.0f};  // wider: its shadow covers the lower one
  return {upper, lower};
}

inline vkclouds::View viewWithSun(const glm::dvec3& sun, glm::vec3 forward = {0.0f, 0.1f, -1.0f}) {
  vkclouds::View view = api_test::viewWith(vkclouds::DepthDirection::Reversed, forward);
  view.sunDirection = {static_cast<float>(sun.x), static_cast<float>(sun.y), static_cast<float>(sun.z)};
  return view;
}

}  // namespace clouds::testing
