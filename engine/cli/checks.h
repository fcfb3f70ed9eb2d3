#pragma once
// Command-line checks the programs share (CLI11 validators), for what CLI11's
// own let through: CLI::Range compares with < and >, so "nan" passes every
// range and "inf" parses; CLI::ExistingFile accepts a FIFO, whose open then
// blocks until something writes to it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace engine::cli {

// A finite number in [lo, hi].
class FiniteRange : public CLI::Validator {
 public:
  static std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%g", v);
    return text;
  }
  FiniteRange(double lo, double hi) {
    name_ = "FINITE";
    description("FINITE in [" + number(lo) + " - " + number(hi) + "]");
    func_ = [lo, hi](const std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
        return "'" + text + "' is not a finite number";
      if (value < lo || value > hi) return "'" + text + "' is outside [" + number(lo) + ", " + number(hi) + "]";
      return {};
    };
  }
};

// CLI11 reads an empty value ('--seed ""' or '--seed=') as not given and keeps the default, silently: an
// empty value is refused instead (a CLI::ValidationError, as the parse's own), except after the flags in
// `allowed`, where "" means none.
inline void refuseEmptyValues(int argc, const char* const* argv, std::initializer_list<std::string_view> allowed = {}) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    std::string_view flag;
    if (argument.empty())
      flag = i > 1 ? std::string_view(argv[i - 1]) : std::string_view("an argument");
    else if (argument.starts_with("--") && argument.ends_with("="))
      flag = argument.substr(0, argument.size() - 1);
    else
      continue;
    if (std::find(allowed.begin(), allowed.end(), flag) != allowed.end()) continue;
    throw CLI::ValidationError(std::string(flag), "an empty value (leave the flag out for its default)");
  }
}

// An existing regular file (not a directory, FIFO, socket or device).
class RegularFile : public CLI::Validator {
 public:
  RegularFile() {
    name_ = "FILE";
    func_ = [](const std::string& path) -> std::string {
      std::error_code error;
      const std::filesystem::file_status status = std::filesystem::status(path, error);
      if (status.type() == std::filesystem::file_type::not_found) return "'" + path + "' does not exist";
      if (error) return "'" + path + "' cannot be examined (" + error.message() + ")";  // too long, a loop, no access
      if (!std::filesystem::is_regular_file(status)) return "'" + path + "' is not a regular file";
      return {};
    };
  }
};

}  // namespace engine::cli
