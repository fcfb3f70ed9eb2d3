#pragma once
// The GPU time of each pass over the last frames, for the timings window:
// a pass that runs only on some frames (a light sweep, a CA step) keeps its
// row, and its mean over the window is what it costs a frame on average, so
// the bars neither jump nor come and go from one frame to the next.
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "engine/gpu/gpu_timer.h"

namespace sky_scene {

struct PassMean {
  std::string name;
  double meanMs = 0.0;  // over the frames in the window, 0 for those it did not run in
};

class PassHistory {
 public:
  explicit PassHistory(std::size_t frames) : frames_(frames) {}

  // One frame's passes; a name seen for the first time is added after the others.
  void add(const std::vector<engine::ScopeTime>& passes);
  // Every pass seen, in the order first seen.
  std::vector<PassMean> means() const;

 private:
  struct Row {
    std::string name;
    std::deque<double> milliseconds;  // newest last, as long as the frames added since it was first seen
  };
  std::size_t frames_;
  std::vector<Row> rows_;
};

}  // namespace sky_scene
