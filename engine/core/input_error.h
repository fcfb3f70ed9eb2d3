#pragma once
// Bad user input: a file, flag or scene parameter that cannot be used. The
// message names the input, the value and what was expected; samples turn it
// into exit code 2.
#include <stdexcept>
#include <string>

namespace engine {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace engine
