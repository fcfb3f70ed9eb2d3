#pragma once
// VK_CHECK and friends: every Vulkan call that can fail goes through one of
// these, so a failure names the call, the place and the VkResult.
#include <vulkan/vulkan.h>

#include <initializer_list>
#include <stdexcept>

namespace engine {

// The enumerator name of a VkResult ("VK_ERROR_DEVICE_LOST"); Debian 12 ships
// no vk_enum_string_helper.h, so this is our own switch.
const char* vkResultName(VkResult result);

class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const char* expression, const char* file, int line);
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

[[noreturn]] void throwVulkanError(VkResult result, const char* expression, const char* file, int line);

// Returns `result` when it is VK_SUCCESS or one of `allowed`, throws otherwise.
VkResult checkAllowed(VkResult result, std::initializer_list<VkResult> allowed, const char* expression,
                      const char* file, int line);

}  // namespace engine

#define VK_CHECK(expr)                                                              \
  do {                                                                              \
    const VkResult vk_check_result_ = (expr);                                       \
    if (vk_check_result_ != VK_SUCCESS)                                             \
      ::engine::throwVulkanError(vk_check_result_, #expr, __FILE__, __LINE__);      \
  } while (false)

// For calls where some non-success codes are expected (VK_SUBOPTIMAL_KHR,
// VK_ERROR_OUT_OF_DATE_KHR, VK_NOT_READY): yields the VkResult to branch on.
#define VK_CHECK_ALLOW(expr, ...) ::engine::checkAllowed((expr), {__VA_ARGS__}, #expr, __FILE__, __LINE__)
