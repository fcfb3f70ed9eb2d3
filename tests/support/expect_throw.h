#pragma once
// Expecting an exception whose message says what went wrong.
#include <gtest/gtest.h>

#include <string>

namespace testing_support {

// Runs `action`, expects it to throw `Error` with `fragment` in its message,
// and returns the message ("" when nothing was thrown) for further checks.
template <typename Error, typename Action>
std::string expectThrowContaining(Action&& action, const std::string& fragment) {
  try {
    action();
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    return message;
  }
  ADD_FAILURE() << "expected an exception saying '" << fragment << "'";
  return "";
}

}  // namespace testing_support
