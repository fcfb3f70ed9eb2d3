#pragma once
// The VkInstance, with validation (core + synchronization) and a debug
// messenger that feeds a ValidationLog.
#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/gpu/validation_log.h"

namespace engine {

struct InstanceOptions {
  std::string applicationName = "vkclouds";
  // Enables VK_LAYER_KHRONOS_validation with synchronization validation.
  bool validation = false;
  // Extra instance extensions, e.g. what glfwGetRequiredInstanceExtensions asks for.
  std::vector<std::string> extensions;
  // Where validation messages go; shared so a caller can read what was said
  // during teardown (leak reports). Created when null.
  std::shared_ptr<ValidationLog> log;
};

class Instance {
 public:
  explicit Instance(const InstanceOptions& options);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance get() const { return instance_; }
  bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
  bool debugUtilsEnabled() const { return debugUtils_; }
  ValidationLog& validationLog() { return *log_; }
  std::shared_ptr<ValidationLog> sharedValidationLog() const { return log_; }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  bool debugUtils_ = false;
  // Heap-allocated so the messenger's user-data pointer stays valid.
  std::shared_ptr<ValidationLog> log_;
};

}  // namespace engine
