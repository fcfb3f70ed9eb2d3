// The public API on a device it is lent: what it requires is reported by
// name, and misuse comes back as an error value naming the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include "samples/sky_scene/clouds_adapter.h"
#include "tests/support/gpu_test.h"
#include "vkclouds/vkclouds.h"

namespace {

using engine::testing::GpuTest;
using vkclouds::ErrorCode;

vkclouds::CloudDesc smallCloud() {
  vkclouds::CloudDesc cloud;
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 16;
  return cloud;
}

class ApiTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    vkclouds::ContextDesc desc;
    desc.device = sky_scene::hostDeviceOf(context());
    const vkclouds::Error error = vkclouds::Context::create(desc, clouds_);
    ASSERT_TRUE(error.ok()) << error.message();
  }
  void TearDown() override {
    clouds_.reset();
    GpuTest::TearDown();
  }
  std::unique_ptr<vkclouds::Context> clouds_;
};

void expectError(const vkclouds::Error& error, ErrorCode code, const std::string& mentions) {
  EXPECT_EQ(error.code, code) << error.message();
  EXPECT_NE(error.what.find(mentions), std::string::npos) << error.message();
  EXPECT_FALSE(error.where.empty());
}

TEST(ApiRequirements, ListsWhatTheModuleNeeds) {
  const std::vector<std::string> lines = vkclouds::Context::requirements();
  std::string all;
  for (const std::string& line : lines) all += line + "\n";
  for (const char* need : {"Vulkan 1.3", "dynamicRendering", "synchronization2", "maintenance4", "shaderStorageImageWriteWithoutFormat"})
    EXPECT_NE(all.find(need), std::string::npos) << need;
}

TEST(ApiRequirements, NullHandlesAreNamed) {
  std::unique_ptr<vkclouds::Context> clouds;
  const vkclouds::Error error = vkclouds::Context::create({}, clouds);
  expectError(error, ErrorCode::MissingFeature, "HostDevice::instance is null");
  for (const char* name : {"physicalDevice", "device", "queue", "getInstanceProcAddr"})
    EXPECT_NE(error.what.find(std::string("HostDevice::") + name + " is null"), std::string::npos) << name;
  EXPECT_EQ(clouds, nullptr);
}

TEST_F(GpuTest, ApiCreationNamesEveryFeatureTheHostDidNotEnable) {
  vkclouds::ContextDesc desc;
  desc.device = sky_scene::hostDeviceOf(context());
  desc.device.enabledFeatures = nullptr;
  desc.device.enabledExtensions.clear();
  std::string messages;
  desc.onMessage = [](void* user, vkclouds::Severity, const char* text) { *static_cast<std::string*>(user) += text; };
  desc.messageUser = &messages;
  std::unique_ptr<vkclouds::Context> clouds;
  const vkclouds::Error error = vkclouds::Context::create(desc, clouds);
  EXPECT_EQ(error.code, ErrorCode::MissingFeature);
  for (const char* name : {"dynamicRendering", "synchronization2", "maintenance4", "shaderStorageImageWriteWithoutFormat"})
    EXPECT_NE(error.what.find(name), std::string::npos) << name << " in: " << error.what;
  EXPECT_EQ(clouds, nullptr);
  EXPECT_NE(messages.find("dynamicRendering"), std::string::npos) << "the message callback hears it too";
}

TEST_F(GpuTest, ApiCreationRejectsFramesInFlightOutOfRange) {
  vkclouds::ContextDesc desc;
  desc.device = sky_scene::hostDeviceOf(context());
  desc.framesInFlight = 0;
  std::unique_ptr<vkclouds::Context> clouds;
  expectError(vkclouds::Context::create(desc, clouds), ErrorCode::InvalidArgument, "framesInFlight");
}

// Allocation callbacks that count what is still allocated.
struct CountingAllocator {
  static CountingAllocator& of(void* user) { return *static_cast<CountingAllocator*>(user); }
  static void* allocate(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
    void* memory = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
    if (memory) {
      of(user).sizes[memory] = size;
      ++of(user).total;
    }
    return memory;
  }
  static void* reallocate(void* user, void* original, size_t size, size_t alignment, VkSystemAllocationScope scope) {
    if (original == nullptr) return allocate(user, size, alignment, scope);
    void* memory = size == 0 ? nullptr : allocate(user, size, alignment, scope);
    if (memory) std::memcpy(memory, original, std::min(size, of(user).sizes.at(original)));
    if (memory || size == 0) release(user, original);
    return memory;
  }
  static void release(void* user, void* memory) {
    if (memory == nullptr) return;
    of(user).sizes.erase(memory);
    std::free(memory);
  }
  VkAllocationCallbacks callbacks() { return {this, allocate, reallocate, release, nullptr, nullptr}; }
  std::map<void*, size_t> sizes;  // what is allocated now
  long total = 0;
};

TEST_F(GpuTest, ApiUsesTheHostsAllocationCallbacksForEverythingAndFreesIt) {
  CountingAllocator counter;
  const VkAllocationCallbacks callbacks = counter.callbacks();
  {
    vkclouds::ContextDesc desc;
    desc.device = sky_scene::hostDeviceOf(context());
    desc.device.allocator = &callbacks;
    std::unique_ptr<vkclouds::Context> clouds;
    ASSERT_TRUE(vkclouds::Context::create(desc, clouds).ok());
    vkclouds::CloudId id;
    ASSERT_TRUE(clouds->addCloud(smallCloud(), id).ok());
    EXPECT_GT(counter.total, 0) << "the driver allocated through the host's callbacks";
    EXPECT_FALSE(counter.sizes.empty());
  }
  EXPECT_TRUE(counter.sizes.empty()) << counter.sizes.size() << " allocations left: " << "everything the module allocated it freed through the same callbacks";
}

TEST_F(ApiTest, BadDescriptionsNameTheField) {
  vkclouds::CloudId id;
  vkclouds::CloudDesc cloud = smallCloud();
  cloud.optics.albedo = 1.5;
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "albedo");
  cloud = smallCloud();
  cloud.optics.orders = std::numeric_limits<double>::quiet_NaN();
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "ms_orders");
  cloud = smallCloud();
  cloud.optics.model = static_cast<vkclouds::ScatteringModel>(7);
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "model 7 is not Escape, Octaves or Orders");
  cloud = smallCloud();
  cloud.simulation.gridY = 0;
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "grid");
  cloud = smallCloud();
  cloud.placement.center.x = std::numeric_limits<float>::quiet_NaN();
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "placement.center");
  cloud = smallCloud();
  cloud.placement.quarterTurns = 4;
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "quarterTurns must be 0 to 3");
  cloud = smallCloud();
  cloud.simulation.shape.assign(257, vkclouds::Ellipsoid{});
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "the shape has 257 ellipsoids, at most 256");
  cloud = smallCloud();
  cloud.simulation.gridX = cloud.simulation.gridY = cloud.simulation.gridZ = 1024;
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "(maxStorageBufferRange)");
  cloud = smallCloud();
  cloud.isStatic = true;
  cloud.staticDensity = {4, 4, 4, std::vector<float>(63, 0.5f)};
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "63 values");
  cloud.staticDensity.values.assign(64, 2.0f);
  expectError(clouds_->addCloud(cloud, id), ErrorCode::InvalidArgument, "outside [0, 1]");
  EXPECT_EQ(clouds_->cloudCount(), 0u) << "a rejected cloud is not added";
}

TEST_F(ApiTest, RemovedAndUnknownIdsAreReported) {
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds_->addCloud(smallCloud(), id).ok());
  EXPECT_TRUE(clouds_->removeCloud(id).ok());
  expectError(clouds_->removeCloud(id), ErrorCode::InvalidUsage, "was removed");
  expectError(clouds_->setOptics(id, {}), ErrorCode::InvalidUsage, "was removed");
  expectError(clouds_->setPlacement(vkclouds::CloudId{999}, {}), ErrorCode::InvalidUsage, "never added");
  expectError(clouds_->updateCloud(vkclouds::CloudId{0}, smallCloud()), ErrorCode::InvalidUsage, "never added");
}

TEST_F(ApiTest, TimeMustNotGoBack) {
  EXPECT_TRUE(clouds_->update(2.0).ok());
  expectError(clouds_->update(1.0), ErrorCode::InvalidUsage, "time went back");
  expectError(clouds_->update(std::numeric_limits<double>::infinity()), ErrorCode::InvalidArgument, "finite");
}

TEST_F(ApiTest, QualityOutOfRangeIsRejectedAndKeepsTheOld) {
  vkclouds::Quality quality = clouds_->quality();
  quality.lightScale = 0.3;
  expectError(clouds_->setQuality(quality), ErrorCode::InvalidArgument, "light scale");
  EXPECT_EQ(clouds_->quality().lightScale, 0.5);
  quality = clouds_->quality();
  quality.temporal = 3;
  expectError(clouds_->setQuality(quality), ErrorCode::InvalidArgument, "temporal must be 1 (off), 4 or 16");
  EXPECT_EQ(clouds_->quality().temporal, 4u);
  quality = clouds_->quality();
  quality.lightSweep = vkclouds::LightSweep::PerSlice;
  quality.lightUpdateFrames = 3;
  expectError(clouds_->setQuality(quality), ErrorCode::InvalidArgument, "per-slice light sweep is whole in one frame");
  EXPECT_EQ(clouds_->quality().lightSweep, vkclouds::LightSweep::Rays);
  quality = clouds_->quality();
  quality.scatteringOrders = 0;
  expectError(clouds_->setQuality(quality), ErrorCode::InvalidArgument, "scattering orders must be 1 to 16");
  EXPECT_EQ(clouds_->quality().scatteringOrders, 1u);
}

TEST_F(ApiTest, ARemovedCloudIsDestroyedOnlyAfterTheFramesInFlight) {
  const vkclouds::MemoryReport empty = clouds_->memory();
  vkclouds::CloudId id;
  ASSERT_TRUE(clouds_->addCloud(smallCloud(), id).ok());
  const vkclouds::MemoryReport withCloud = clouds_->memory();
  EXPECT_GT(withCloud.deviceBytes, empty.deviceBytes);
  ASSERT_TRUE(clouds_->removeCloud(id).ok());
  EXPECT_EQ(clouds_->memory().deviceBytes, withCloud.deviceBytes) << "frames in flight may still read it";
}

}  // namespace
