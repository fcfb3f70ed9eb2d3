#pragma once
// A progress report for long work (warm-ups, long simulations, benchmarks):
// one line on a terminal, rewritten in place ("\r") at most ten times a
// second and ended when the work is; nothing at all when the stream is not a
// terminal, so logs and pipes stay clean.
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace engine {

// Whether standard error is a terminal (where ProgressLine writes by default).
bool stderrIsTerminal();

class ProgressLine {
 public:
  ProgressLine(std::string label, uint64_t total);
  // For tests: writes to `out` as if it were a terminal when `terminal`.
  ProgressLine(std::string label, uint64_t total, std::ostream& out, bool terminal);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // `done` of the total; `detail` follows the count ("cloud 3: 60 steps").
  void update(uint64_t done, const std::string& detail = {});
  // Erases the line (before other output on the terminal, or when the work's
  // own report follows); the next update draws it again.
  void clear();

 private:
  void write(uint64_t done, const std::string& detail);

  std::string label_;
  uint64_t total_;
  std::ostream& out_;
  bool terminal_;
  bool written_ = false;
  std::size_t lastLength_ = 0;
  std::chrono::steady_clock::time_point start_, lastWrite_;
};

}  // namespace engine
