#pragma once
// How the public API turns the module's exceptions into vkclouds::Error
// values: every entry point runs its body through guarded().
#include <functional>
#include <stdexcept>
#include <string>

#include "vkclouds/error.h"

namespace clouds::api {

// Misuse of the API that the caller can correct (an unknown id, a layout it did not say).
class UsageError : public std::logic_error {
 public:
  explicit UsageError(const std::string& message) : std::logic_error(message) {}
};

// A device that lacks what the module needs.
class MissingFeatureError : public std::runtime_error {
 public:
  explicit MissingFeatureError(const std::string& message) : std::runtime_error(message) {}
};

// Runs `body`; an exception becomes an Error with `where` and the exception's message.
vkclouds::Error guarded(const char* where, const std::function<void()>& body) noexcept;

}  // namespace clouds::api
