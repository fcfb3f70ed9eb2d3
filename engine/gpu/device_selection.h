#pragma once
// Picking a physical device: pure logic, unit-tested without a GPU.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace engine {

struct DeviceCandidate {
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  // Empty when the device can run vkclouds; otherwise why it cannot.
  std::string unsuitableReason;
};

// Discrete beats integrated beats virtual beats CPU beats other.
int deviceTypeRank(VkPhysicalDeviceType type);
const char* deviceTypeName(VkPhysicalDeviceType type);

// Chooses the best suitable candidate. A non-empty `requestedName` keeps only
// candidates whose name contains it (case-insensitive). Throws
// std::runtime_error naming every candidate when nothing qualifies.
std::size_t chooseDevice(const std::vector<DeviceCandidate>& candidates, std::string_view requestedName);

}  // namespace engine
