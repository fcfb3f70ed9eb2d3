#include "tests/support/golden_image.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace engine::testing {

ImageComparison compareImages(const Rgba8Image& actual, const Rgba8Image& expected, double percentile) {
  if (actual.width != expected.width || actual.height != expected.height)
    throw std::invalid_argument("images differ in size: " + std::to_string(actual.width) + "x" +
                                std::to_string(actual.height) + " vs " + std::to_string(expected.width) + "x" +
                                std::to_string(expected.height));
  ImageComparison result;
  result.diff = {actual.width, actual.height, std::vector<uint8_t>(actual.pixels.size(), 255)};
  std::vector<int> differences;
  differences.reserve(actual.pixels.size() / 4 * 3);
  double sum = 0;
  for (std::size_t p = 0; p < actual.pixels.size(); p += 4)
    for (std::size_t c = 0; c < 3; ++c) {
      const int d = std::abs(int{actual.pixels[p + c]} - int{expected.pixels[p + c]});
      differences.push_back(d);
      sum += d;
      result.maxDifference = std::max(result.maxDifference, d);
      result.diff.pixels[p + c] = static_cast<uint8_t>(std::min(255, d * 4));
    }
  result.meanDifference = sum / static_cast<double>(differences.size());
  const auto at = static_cast<std::size_t>(percentile * static_cast<double>(differences.size() - 1));
  std::nth_element(differences.begin(), differences.begin() + static_cast<std::ptrdiff_t>(at), differences.end());
  result.percentileDifference = differences[at];
  return result;
}

std::string checkGolden(const std::string& name, const Rgba8Image& actual, const ImageTolerance& tolerance) {
  namespace fs = std::filesystem;
  const fs::path golden = fs::path(VKCLOUDS_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
  const fs::path outputs = fs::path(VKCLOUDS_BINARY_DIR) / "test-output";
  fs::create_directories(outputs);
  const char* bless = std::getenv("VKCLOUDS_BLESS_GOLDENS");
  if (bless && std::string(bless) == "1") {
    writePng(golden, actual);
    return {};
  }
  const fs::path actualFile = outputs / (name + ".actual.png");
  if (!fs::exists(golden)) {
    writePng(actualFile, actual);
    return "golden " + golden.string() + " is missing; the actual image is " + actualFile.string() +
           " (after looking at it: cmake --build build --target bless-goldens)";
  }
  const ImageComparison comparison = compareImages(actual, readPng(golden), tolerance.percentile);
  if (comparison.meanDifference <= tolerance.maxMeanDifference &&
      comparison.percentileDifference <= tolerance.maxPercentileDifference)
    return {};
  writePng(actualFile, actual);
  const fs::path diffFile = outputs / (name + ".diff.png");
  writePng(diffFile, comparison.diff);
  return "image differs from " + golden.string() + ": mean " + std::to_string(comparison.meanDifference) +
         " (limit " + std::to_string(tolerance.maxMeanDifference) + "), " + std::to_string(tolerance.percentile * 100) +
         "th percentile " + std::to_string(comparison.percentileDifference) + " (limit " +
         std::to_string(tolerance.maxPercentileDifference) + "), max " + std::to_string(comparison.maxDifference) +
         "; see " + actualFile.string() + " and " + diffFile.string();
}

}  // namespace engine::testing
