#include "tools/cloud_bench/frame_statistics.h"

#include <algorithm>

namespace bench {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

double cloudsWorstMs(const std::vector<FrameTime>& frames) {
  std::vector<double> rest;
  double worst = 0.0;
  for (const FrameTime& f : frames) {
    rest.push_back(f.all - f.clouds);
    worst = std::max(worst, f.clouds);
  }
  return frames.empty() ? 0.0 : worst + median(rest);
}

}  // namespace bench
