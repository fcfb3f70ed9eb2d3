#include "engine/gpu/device_selection.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace engine {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string describeCandidates(const std::vector<DeviceCandidate>& candidates) {
  std::string text;
  for (const DeviceCandidate& candidate : candidates) {
    text += "\n  " + candidate.name + " (" + deviceTypeName(candidate.type) + ")";
    if (!candidate.unsuitableReason.empty()) text += ": unsuitable, " + candidate.unsuitableReason;
  }
  return text;
}

}  // namespace

int deviceTypeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 1;
    default:
      return 0;
  }
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "CPU";
    default:
      return "other";
  }
}

std::size_t chooseDevice(const std::vector<DeviceCandidate>& candidates, std::string_view requestedName) {
  if (candidates.empty())
    throw std::runtime_error("no Vulkan device found (Debian: apt install mesa-vulkan-drivers for the lavapipe CPU "
                             "driver)");
  const std::string wanted = lowercase(requestedName);
  std::size_t best = candidates.size();
  bool anyNameMatch = false;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const DeviceCandidate& candidate = candidates[i];
    if (!wanted.empty() && lowercase(candidate.name).find(wanted) == std::string::npos) continue;
    anyNameMatch = true;
    if (!candidate.unsuitableReason.empty()) continue;
    if (best == candidates.size() || deviceTypeRank(candidate.type) > deviceTypeRank(candidates[best].type)) best = i;
  }
  if (best != candidates.size()) return best;
  if (!wanted.empty() && !anyNameMatch)
    throw std::runtime_error("no Vulkan device name contains '" + std::string(requestedName) +
                             "'; devices found:" + describeCandidates(candidates));
  throw std::runtime_error("no suitable Vulkan device" +
                           (wanted.empty() ? std::string() : " named like '" + std::string(requestedName) + "'") +
                           "; devices found:" + describeCandidates(candidates));
}

}  // namespace engine
