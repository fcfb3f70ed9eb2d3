#pragma once
// Golden-image comparison for tier-3 tests. A mismatch (or a missing golden)
// fails and writes <name>.actual.png and <name>.diff.png to
// build/test-output/. With VKCLOUDS_BLESS_GOLDENS=1 the actual image
// replaces the golden instead (`cmake --build build --target bless-goldens`);
// look at it before committing.
#include <string>

#include "engine/platform/png.h"

namespace engine::testing {

struct ImageTolerance {
  double maxMeanDifference = 1.0;       // mean absolute RGB difference, in 8-bit steps
  double percentile = 0.995;            // this share of channel differences must be...
  double maxPercentileDifference = 12;  // ...at most this many 8-bit steps
};

struct ImageComparison {
  double meanDifference = 0;
  double percentileDifference = 0;
  int maxDifference = 0;
  Rgba8Image diff;  // |a - b| scaled x4, for people
};

ImageComparison compareImages(const Rgba8Image& actual, const Rgba8Image& expected, double percentile);

// Returns an empty string when `actual` matches tests/golden/<name>.png, else why not.
std::string checkGolden(const std::string& name, const Rgba8Image& actual, const ImageTolerance& tolerance = {});

}  // namespace engine::testing
