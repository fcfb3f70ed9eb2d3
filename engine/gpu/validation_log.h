#pragma once
// Collects what the validation layers say. Tests assert it stays empty; the
// sample prints the counts at exit.
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace engine {

class ValidationLog {
 public:
  enum class Severity { Warning, Error };

  void record(Severity severity, std::string message);

  std::size_t errorCount() const;
  std::size_t warningCount() const;
  std::size_t messageCount() const { return errorCount() + warningCount(); }
  // The first messages, each prefixed with its severity (kept to a bounded number).
  std::vector<std::string> messages() const;
  void clear();

  // When set, every message is also printed to stderr as it arrives.
  void setEcho(bool echo);

 private:
  static constexpr std::size_t kKeptMessages = 64;
  mutable std::mutex mutex_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
  bool echo_ = true;
  std::vector<std::string> messages_;
};

}  // namespace engine
