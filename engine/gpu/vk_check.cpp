#include "engine/gpu/vk_check.h"

#include <algorithm>
#include <string>

namespace engine {

const char* vkResultName(VkResult result) {
  switch (result) {
#define VKCLOUDS_RESULT_CASE(name) \
  case name:                       \
    return #name;
    VKCLOUDS_RESULT_CASE(VK_SUCCESS)
    VKCLOUDS_RESULT_CASE(VK_NOT_READY)
    VKCLOUDS_RESULT_CASE(VK_TIMEOUT)
    VKCLOUDS_RESULT_CASE(VK_EVENT_SET)
    VKCLOUDS_RESULT_CASE(VK_EVENT_RESET)
    VKCLOUDS_RESULT_CASE(VK_INCOMPLETE)
    VKCLOUDS_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    VKCLOUDS_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    VKCLOUDS_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    VKCLOUDS_RESULT_CASE(VK_ERROR_DEVICE_LOST)
    VKCLOUDS_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    VKCLOUDS_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    VKCLOUDS_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    VKCLOUDS_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    VKCLOUDS_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    VKCLOUDS_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    VKCLOUDS_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    VKCLOUDS_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
    VKCLOUDS_RESULT_CASE(VK_ERROR_UNKNOWN)
    VKCLOUDS_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    VKCLOUDS_RESULT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    VKCLOUDS_RESULT_CASE(VK_ERROR_FRAGMENTATION)
    VKCLOUDS_RESULT_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    VKCLOUDS_RESULT_CASE(VK_PIPELINE_COMPILE_REQUIRED)
    VKCLOUDS_RESULT_CASE(VK_ERROR_SURFACE_LOST_KHR)
    VKCLOUDS_RESULT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    VKCLOUDS_RESULT_CASE(VK_SUBOPTIMAL_KHR)
    VKCLOUDS_RESULT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    VKCLOUDS_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
    VKCLOUDS_RESULT_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
    VKCLOUDS_RESULT_CASE(VK_ERROR_INVALID_SHADER_NV)
    VKCLOUDS_RESULT_CASE(VK_ERROR_INVALID_DRM_FORMAT_MODIFIER_PLANE_LAYOUT_EXT)
    VKCLOUDS_RESULT_CASE(VK_ERROR_NOT_PERMITTED_KHR)
    VKCLOUDS_RESULT_CASE(VK_THREAD_IDLE_KHR)
    VKCLOUDS_RESULT_CASE(VK_THREAD_DONE_KHR)
    VKCLOUDS_RESULT_CASE(VK_OPERATION_DEFERRED_KHR)
    VKCLOUDS_RESULT_CASE(VK_OPERATION_NOT_DEFERRED_KHR)
#undef VKCLOUDS_RESULT_CASE
    default:
      return "VK_RESULT_UNKNOWN_VALUE";
  }
}

namespace {
std::string describe(VkResult result, const char* expression, const char* file, int line) {
  return std::string(expression) + " failed with " + vkResultName(result) + " (" + std::to_string(result) + ") at " +
         file + ":" + std::to_string(line);
}
}  // namespace

VulkanError::VulkanError(VkResult result, const char* expression, const char* file, int line)
    : std::runtime_error(describe(result, expression, file, line)), result_(result) {}

void throwVulkanError(VkResult result, const char* expression, const char* file, int line) {
  throw VulkanError(result, expression, file, line);
}

VkResult checkAllowed(VkResult result, std::initializer_list<VkResult> allowed, const char* expression,
                      const char* file, int line) {
  if (result == VK_SUCCESS || std::find(allowed.begin(), allowed.end(), result) != allowed.end()) return result;
  throwVulkanError(result, expression, file, line);
}

}  // namespace engine
