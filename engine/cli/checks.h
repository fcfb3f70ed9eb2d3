#pragma once
// Command-line checks the programs share (CLI11 validators), for what CLI11's
// own let through: CLI::Range compares with < and >, so "nan" passes every
// range and "inf" parses; CLI::ExistingFile accepts a FIFO, whose open then
// blocks until something writes to it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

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

// An existing regular file (not a directory, FIFO, socket or device).
class RegularFile : public CLI::Validator {
 public:
  RegularFile() {
    name_ = "FILE";
    func_ = [](const std::string& path) -> std::string {
      std::error_code error;
      const std::filesystem::file_status status = std::filesystem::status(path, error);
      if (error || !std::filesystem::exists(status)) return "'" + path + "' does not exist";
      if (!std::filesystem::is_regular_file(status)) return "'" + path + "' is not a regular file";
      return {};
    };
  }
};

}  // namespace engine::cli
