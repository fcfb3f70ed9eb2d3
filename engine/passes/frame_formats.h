#pragma once
// The formats of the frame's shared attachments: every pass that draws into
// the HDR colour or tests against the scene depth builds its pipeline for these.
#include <vulkan/vulkan.h>

namespace engine {

inline constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;  // reversed Z: 0 is infinitely far

}  // namespace engine
