#include "samples/sky_scene/frame_times.h"

#include <cstdio>
#include <string>

#include "engine/platform/file_output.h"

namespace sky_scene {

std::size_t FrameTimesLog::frames() const {
  std::size_t both = 0;
  for (const auto& entry : host_) both += clouds_.count(entry.first);
  return both;
}

void FrameTimesLog::write(const std::filesystem::path& file) const {
  std::vector<std::string> columns;
  std::map<std::string, std::size_t> columnOf;
  std::vector<std::pair<uint64_t, std::vector<double>>> rows;
  for (const auto& [frame, host] : host_) {
    const auto clouds = clouds_.find(frame);
    if (clouds == clouds_.end()) continue;
    std::vector<double> row(columns.size(), 0.0);
    auto put = [&](const std::string& name, double milliseconds) {
      const auto [at, added] = columnOf.try_emplace(name, columns.size());
      if (added) columns.push_back(name);
      if (at->second >= row.size()) row.resize(at->second + 1, 0.0);
      row[at->second] += milliseconds;
    };
    for (const engine::ScopeTime& scope : host) put(scope.name, scope.milliseconds);
    for (const engine::ScopeTime& scope : clouds->second) put("clouds/" + scope.name, scope.milliseconds);
    rows.emplace_back(frame, std::move(row));
  }
  // The names are the passes' own; one holding a comma or a quote is quoted all the same.
  auto field = [](const std::string& name) {
    if (name.find_first_of(",\"") == std::string::npos) return name;
    std::string quoted = "\"";
    for (char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  };
  std::string text = "frame";
  for (const std::string& name : columns) text += "," + field(name);
  text += "\n";
  char number[32];
  for (const auto& [frame, values] : rows) {
    text += std::to_string(frame);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::snprintf(number, sizeof(number), ",%.4f", c < values.size() ? values[c] : 0.0);
      text += number;
    }
    text += "\n";
  }
  engine::writeFileAtomically(file, text);
}

}  // namespace sky_scene
