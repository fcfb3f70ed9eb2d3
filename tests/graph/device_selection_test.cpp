// Physical-device choice: type ranking, name filter and errors (no GPU).
#include <gtest/gtest.h>

#include "engine/gpu/device_selection.h"
#include "tests/support/expect_throw.h"

namespace engine {
namespace {

const std::vector<DeviceCandidate> kMachine = {
    {"llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, ""},
    {"Intel(R) UHD Graphics 770", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, ""},
    {"NVIDIA GeForce RTX 4070", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, ""},
};

TEST(DeviceSelection, PrefersDiscreteThenIntegratedThenCpu) {
  EXPECT_EQ(chooseDevice(kMachine, ""), 2u);
  std::vector<DeviceCandidate> noDiscrete(kMachine.begin(), kMachine.begin() + 2);
  EXPECT_EQ(chooseDevice(noDiscrete, ""), 1u);
  std::vector<DeviceCandidate> cpuOnly(kMachine.begin(), kMachine.begin() + 1);
  EXPECT_EQ(chooseDevice(cpuOnly, ""), 0u);
}

TEST(DeviceSelection, NameFilterIsACaseInsensitiveSubstring) {
  EXPECT_EQ(chooseDevice(kMachine, "LLVMPIPE"), 0u);
  EXPECT_EQ(chooseDevice(kMachine, "uhd"), 1u);
}

TEST(DeviceSelection, SkipsUnsuitableDevices) {
  std::vector<DeviceCandidate> machine = kMachine;
  machine[2].unsuitableReason = "supports Vulkan 1.2, 1.3 is required";
  EXPECT_EQ(chooseDevice(machine, ""), 1u);
  testing_support::expectThrowContaining<std::runtime_error>([&] { chooseDevice(machine, "rtx"); }, "1.3 is required");
}

TEST(DeviceSelection, UnknownNameListsTheDevices) {
  const std::string message =
      testing_support::expectThrowContaining<std::runtime_error>([&] { chooseDevice(kMachine, "radeon"); }, "'radeon'");
  EXPECT_NE(message.find("llvmpipe"), std::string::npos) << message;
  EXPECT_NE(message.find("RTX 4070 (discrete GPU)"), std::string::npos) << message;
}

TEST(DeviceSelection, NoDeviceAtAll) {
  testing_support::expectThrowContaining<std::runtime_error>([&] { chooseDevice({}, ""); }, "no Vulkan device found");
}

}  // namespace
}  // namespace engine
