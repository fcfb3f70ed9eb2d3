#pragma once
// vkclouds: errors cross the API as values, never as exceptions.
#include <string>

#include "vkclouds/export.h"

namespace vkclouds {

enum class ErrorCode {
  None,
  InvalidArgument,   // a value outside its range, a null handle, a malformed description
  InvalidUsage,      // a call out of order: an unknown cloud id, a layout or format the module was not told
  MissingFeature,    // the host's device lacks a version, feature, extension, format or limit the module needs
  OutOfMemory,       // host or device memory ran out
  VulkanError,       // a Vulkan call failed (the message names the call and the VkResult)
};

VKCLOUDS_API const char* errorCodeName(ErrorCode code);

struct Error {
  ErrorCode code = ErrorCode::None;
  std::string what;   // what went wrong, naming the value and what was expected
  std::string where;  // the entry point (and object) it happened in, e.g. "vkclouds::Context::addCloud"

  bool ok() const { return code == ErrorCode::None; }
  explicit operator bool() const { return !ok(); }  // true when there is an error
  // "where: what (code)", for logs.
  VKCLOUDS_API std::string message() const;
};

}  // namespace vkclouds
