// A simulation's device footprint, known before it is built: a lower bound of
// what it allocates, and the check that refuses a grid the device cannot hold
// before any allocation.
#include <gtest/gtest.h>

#include "engine/core/input_error.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/memory.h"
#include "modules/clouds/sim/cloud_simulation.h"
#include "modules/clouds/sim/simulation_footprint.h"
#include "tests/support/expect_throw.h"
#include "tests/support/gpu_test.h"

namespace clouds {
namespace {

class SimulationFootprintTest : public engine::testing::GpuTestWith<CloudKernels> {
 protected:
  static SimulationSettings cube(uint32_t side) {
    SimulationSettings settings;
    settings.ca.size = {side, side, side};
    return settings;
  }
};

// Sizes a message compares read apart: whole MiB where those differ, bytes where they would read the same.
TEST(MebibytesApart, WholeMiBUnlessTheyWouldReadTheSame) {
  constexpr VkDeviceSize kMiB = VkDeviceSize{1} << 20;
  const engine::SizesApart apart = engine::mebibytesApart(2049 * kMiB, 2048 * kMiB);
  EXPECT_EQ(apart.first, "2049 MiB");
  EXPECT_EQ(apart.second, "2048 MiB");
  const engine::SizesApart close = engine::mebibytesApart(2047 * kMiB + 5, 2047 * kMiB + 9);  // both "2048 MiB"
  EXPECT_EQ(close.first, std::to_string(2047 * kMiB + 5) + " bytes");
  EXPECT_EQ(close.second, std::to_string(2047 * kMiB + 9) + " bytes");
  EXPECT_EQ(engine::mebibytesApart(kMiB, kMiB).first, "1 MiB") << "equal sizes need no bytes";
}

TEST_F(SimulationFootprintTest, IsTheBulkOfWhatTheSimulationAllocates) {
  for (const uint32_t side : {32u, 96u}) {
    const SimulationSettings settings = cube(side);
    const VkDeviceSize before = context().memory().usedBytes();
    const CloudSimulation simulation(context(), shared(), settings, "footprint");
    const VkDeviceSize allocated = context().memory().usedBytes() - before;
    const std::size_t footprint = footprintOf(settings).total();
    EXPECT_LE(footprint, allocated) << side << "^3: the check must never refuse what fits";
    EXPECT_GE(footprint, allocated / 2) << side << "^3: and not miss most of it";
  }
}

TEST_F(SimulationFootprintTest, AGridBeyondTheStorageLimitIsRefusedBeforeAnythingIsAllocated) {
  const VkDeviceSize limit = context().limits().maxStorageBufferRange;
  // The smallest cube whose CA state (at least 4 bits a voxel) exceeds the limit.
  uint32_t side = 16;
  while (footprintOf(cube(side)).stateBytes <= limit) side *= 2;
  const VkDeviceSize before = context().memory().usedBytes();
  const std::string message = testing_support::expectThrowContaining<engine::InputError>(
      [&] { CloudSimulation(context(), shared(), cube(side), "too big"); }, "(maxStorageBufferRange)");
  EXPECT_NE(message.find(std::to_string(side) + "x" + std::to_string(side)), std::string::npos) << message;
  EXPECT_EQ(context().memory().usedBytes(), before);
}

TEST_F(SimulationFootprintTest, WhatTheHeapHasNoRoomForIsRefusedWithWhatIsLeft) {
  const SimulationSettings settings = cube(128);
  const std::size_t footprint = footprintOf(settings).total();
  // Another user of the heap leaves half a simulation's room.
  const VkDeviceSize left = context().memory().deviceLocalBytesLeft();
  ASSERT_GT(left, footprint);
  const engine::Buffer filler(context(), {left - footprint / 2, VK_BUFFER_USAGE_TRANSFER_DST_BIT}, "heap filler");
  const std::string message = testing_support::expectThrowContaining<engine::InputError>(
      [&] { CloudSimulation(context(), shared(), settings, "one more"); }, "of device memory; the device has");
  EXPECT_NE(message.find("a 128x128x128 simulation needs at least " + std::to_string((footprint + (1u << 20) - 1) >> 20) +
                         " MiB"), std::string::npos) << message;
}

}  // namespace
}  // namespace clouds
