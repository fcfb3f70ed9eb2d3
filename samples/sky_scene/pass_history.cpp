#include "samples/sky_scene/pass_history.h"

#include <algorithm>
#include <numeric>

namespace sky_scene {

void PassHistory::add(const std::vector<engine::ScopeTime>& passes) {
  for (Row& row : rows_) row.milliseconds.push_back(0.0);
  for (const engine::ScopeTime& pass : passes) {
    auto row = std::find_if(rows_.begin(), rows_.end(), [&](const Row& r) { return r.name == pass.name; });
    if (row == rows_.end()) {
      rows_.push_back({pass.name, {0.0}});
      row = rows_.end() - 1;
    }
    row->milliseconds.back() += pass.milliseconds;  // a name timed twice in a frame counts once, summed
  }
  for (Row& row : rows_)
    while (row.milliseconds.size() > frames_) row.milliseconds.pop_front();
}

std::vector<PassMean> PassHistory::means() const {
  std::vector<PassMean> means;
  for (const Row& row : rows_) {
    const double sum = std::accumulate(row.milliseconds.begin(), row.milliseconds.end(), 0.0);
    means.push_back({row.name, sum / static_cast<double>(row.milliseconds.size())});
  }
  return means;
}

}  // namespace sky_scene
