// Device creation and teardown, leaks, limits and VK_CHECK (lavapipe, validation on).
#include <gtest/gtest.h>

#include <sstream>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/vk_check.h"
#include "tests/support/expect_throw.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_shaders.h"

namespace engine {
namespace {

using testing::GpuTest;
using testing::validatedContextOptions;

std::string joined(const ValidationLog& log) {
  std::string text;
  for (const std::string& m : log.messages()) text += m + "\n";
  return text;
}

// A log that keeps its messages quiet (some of these tests expect messages), and a validated context's options
// that write to it.
std::shared_ptr<ValidationLog> quietLog() {
  auto log = std::make_shared<ValidationLog>();
  log->setEcho(false);
  return log;
}
GpuContextOptions loggingTo(const std::shared_ptr<ValidationLog>& log) {
  GpuContextOptions options = validatedContextOptions();
  options.validationLog = log;
  return options;
}

TEST(GpuContextLifetime, CreateUseAndDestroyWithoutLeaks) {
  const auto log = quietLog();
  {
    GpuContext context(loggingTo(log));
    EXPECT_TRUE(context.validationEnabled());
    EXPECT_FALSE(context.deviceName().empty());
    Buffer buffer(context, {4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT}, "leak test buffer");
    Image image(context, ImageDesc::image3D({8, 8, 8}, VK_FORMAT_R16_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT), "leak test image");
    Pipeline pipeline = createComputePipeline(
        context, {"fill_squares", tests::testShader("fill_squares.comp"), {64, 1, 1}, 8});
  }
  EXPECT_EQ(log->messageCount(), 0u) << joined(*log);
}

TEST(GpuContextLifetime, ALeakedObjectIsReportedAtTeardown) {
  // The control for the test above: a leak must not go unnoticed.
  const auto log = quietLog();
  {
    GpuContext context(loggingTo(log));
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 256;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer leaked;
    VK_CHECK(vkCreateBuffer(context.device(), &info, nullptr, &leaked));
  }
  EXPECT_GT(log->errorCount(), 0u);
  EXPECT_NE(joined(*log).find("VkBuffer"), std::string::npos) << joined(*log);
}

TEST(GpuContextLifetime, AProgramRunWithValidationEndsWithExitCode1WhenTheLayersSpoke) {
  const auto log = quietLog();
  GpuContext context(loggingTo(log));
  std::ostringstream clean;
  EXPECT_EQ(reportValidation(context, clean), 0);
  EXPECT_EQ(clean.str(), "validation: 0 error(s), 0 warning(s)\n");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 256;  // and no usage: invalid (VUID-VkBufferCreateInfo-usage-requiredbitmask)
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(context.device(), &info, nullptr, &buffer) == VK_SUCCESS) vkDestroyBuffer(context.device(), buffer, nullptr);
  std::ostringstream spoke;
  EXPECT_EQ(reportValidation(context, spoke), 1);
  EXPECT_NE(spoke.str().find("validation: 1 error(s)"), std::string::npos) << spoke.str() << joined(*log);
}

class GpuContextTest : public GpuTest {};

TEST_F(GpuContextTest, StorageBufferBeyondTheDeviceLimitFailsClearly) {
  const VkDeviceSize limit = context().limits().maxStorageBufferRange;
  const std::string message = testing_support::expectThrowContaining<std::runtime_error>(
      [&] { Buffer tooBig(context(), {limit + 1, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT}, "grid state"); }, "'grid state'");
  EXPECT_NE(message.find("maxStorageBufferRange"), std::string::npos) << message;
}

TEST_F(GpuContextTest, AllocationBeyondTheHeapFailsClearly) {
  // Larger than any heap lavapipe or a desktop GPU has, but a valid buffer size.
  const VkDeviceSize huge = VkDeviceSize{1} << 46;
  testing_support::expectThrowContaining<std::runtime_error>(
      [&] { Buffer tooBig(context(), {huge, VK_BUFFER_USAGE_TRANSFER_DST_BIT}, "huge"); }, "'huge'");
}

TEST_F(GpuContextTest, UnsupportedImageUsageFailsClearly) {
  testing_support::expectThrowContaining<std::runtime_error>(
      [&] {
        Image image(context(), ImageDesc::image2D(8, 8, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_STORAGE_BIT), "depth as storage");
      },
      "'depth as storage'");
}

TEST(VkCheck, NamesTheExpressionTheResultAndThePlace) {
  try {
    VK_CHECK(VK_ERROR_DEVICE_LOST);
    FAIL();
  } catch (const VulkanError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.result(), VK_ERROR_DEVICE_LOST);
    EXPECT_NE(message.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << message;
    EXPECT_NE(message.find("context_test.cpp:"), std::string::npos) << message;
  }
  EXPECT_EQ(VK_CHECK_ALLOW(VK_SUBOPTIMAL_KHR, VK_SUBOPTIMAL_KHR), VK_SUBOPTIMAL_KHR);
  EXPECT_THROW(VK_CHECK_ALLOW(VK_ERROR_OUT_OF_DATE_KHR, VK_SUBOPTIMAL_KHR), VulkanError);
  EXPECT_STREQ(vkResultName(VK_ERROR_OUT_OF_POOL_MEMORY), "VK_ERROR_OUT_OF_POOL_MEMORY");
}

}  // namespace
}  // namespace engine
