#include "engine/platform/progress_line.h"

#include <unistd.h>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

namespace engine {

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

ProgressLine::ProgressLine(std::string label, uint64_t total)
    : ProgressLine(std::move(label), total, std::cerr, stderrIsTerminal()) {}

ProgressLine::ProgressLine(std::string label, uint64_t total, std::ostream& out, bool terminal)
    : label_(std::move(label)), total_(total), out_(out), terminal_(terminal), start_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() {
  if (written_) out_ << "\n" << std::flush;  // the last state stays on screen
}

void ProgressLine::update(uint64_t done, const std::string& detail) {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  // The first, the last and at most ten a second between: a terminal that redraws each step slows the work.
  if (written_ && done < total_ && now - lastWrite_ < std::chrono::milliseconds(100)) return;
  lastWrite_ = now;
  write(done, detail);
}

void ProgressLine::clear() {
  if (!written_) return;
  out_ << "\r" << std::string(lastLength_, ' ') << "\r" << std::flush;
  written_ = false;
  lastLength_ = 0;
}

void ProgressLine::write(uint64_t done, const std::string& detail) {
  std::ostringstream line;
  line << label_ << ": " << done << "/" << total_;
  if (total_ > 0) line << " (" << (100 * done / total_) << "%)";
  const double seconds = std::chrono::duration<double>(lastWrite_ - start_).count();
  line << ", " << std::fixed << std::setprecision(1) << seconds << " s";
  if (!detail.empty()) line << ", " << detail;
  std::string text = line.str();
  const std::size_t length = text.size();
  if (length < lastLength_) text.append(lastLength_ - length, ' ');  // blank what a longer line left
  lastLength_ = length;
  out_ << "\r" << text << std::flush;
  written_ = true;
}

}  // namespace engine
