#include "engine/gpu/validation_log.h"

#include <cstdio>

namespace engine {

void ValidationLog::record(Severity severity, std::string message) {
  std::lock_guard lock(mutex_);
  (severity == Severity::Error ? errors_ : warnings_)++;
  std::string line = (severity == Severity::Error ? "validation error: " : "validation warning: ") + message;
  if (echo_) std::fprintf(stderr, "%s\n", line.c_str());
  if (messages_.size() < kKeptMessages) messages_.push_back(std::move(line));
}

std::size_t ValidationLog::errorCount() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

std::size_t ValidationLog::warningCount() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

void ValidationLog::clear() {
  std::lock_guard lock(mutex_);
  errors_ = warnings_ = 0;
  messages_.clear();
}

void ValidationLog::setEcho(bool echo) {
  std::lock_guard lock(mutex_);
  echo_ = echo;
}

}  // namespace engine
