#pragma once
// A public-API host for scene tests: a context on the test's device, small
// simulated clouds placed around the viewer, one frame submitted and waited for.
#include <gtest/gtest.h>

#include <memory>

#include "samples/sky_scene/clouds_adapter.h"
#include "tests/api/api_host.h"
#include "tests/support/gpu_test.h"
#include "vkclouds/vkclouds.h"

namespace api_test {

using engine::testing::GpuTest;

const glm::vec3 kNorth{0.0f, 0.1f, -1.0f}, kSouth{0.0f, 0.1f, 1.0f};

// A small simulated cloud `metres` north of the viewer (or south, for negative distances), `x` metres east.
inline vkclouds::CloudDesc cloudAt(float x, float metres) {
  vkclouds::CloudDesc cloud;
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 16;
  cloud.placement.center = {x, 1200.0f, -metres};
  cloud.placement.size = {400.0f, 300.0f, 400.0f};
  return cloud;
}

class ApiSceneTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    images_ = std::make_unique<HostImages>(context());
  }
  void TearDown() override {
    clouds_.reset();
    images_.reset();
    GpuTest::TearDown();
  }

  void makeContext(const vkclouds::Quality& quality) {
    vkclouds::ContextDesc desc;
    desc.device = sky_scene::hostDeviceOf(context());
    desc.framesInFlight = 1;
    desc.quality = quality;
    ASSERT_TRUE(vkclouds::Context::create(desc, clouds_).ok());
  }
  vkclouds::CloudId add(const vkclouds::CloudDesc& cloud) {
    vkclouds::CloudId id;
    const vkclouds::Error error = clouds_->addCloud(cloud, id);
    EXPECT_TRUE(error.ok()) << error.message();
    return id;
  }
  vkclouds::CloudStatus status(vkclouds::CloudId id) const {
    vkclouds::CloudStatus s;
    EXPECT_TRUE(clouds_->cloudStatus(id, s).ok());
    return s;
  }
  // One frame at `seconds` looking `forward`, submitted and waited for.
  vkclouds::FrameStats frame(double seconds, glm::vec3 forward = kNorth) {
    EXPECT_TRUE(clouds_->update(seconds).ok());
    vkclouds::Error error;
    context().submitAndWait([&](VkCommandBuffer cmd) {
      images_->clear(cmd, 0.0f);
      error = clouds_->record(cmd, viewWith(vkclouds::DepthDirection::Reversed, forward), images_->targets());
    });
    EXPECT_TRUE(error.ok()) << error.message();
    return clouds_->lastFrameStats();
  }

  std::unique_ptr<HostImages> images_;
  std::unique_ptr<vkclouds::Context> clouds_;
};

}  // namespace api_test
