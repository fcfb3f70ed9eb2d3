#pragma once
// A variant kernel, given as SPIR-V, timed against the built-in one in
// alternation (timeGpuRounds), each on its own copy of the same input.
#include <cstdint>
#include <string>
#include <vector>

#include "tools/cloud_bench/gpu_timing.h"

namespace bench {

struct Comparison {
  std::string file;        // empty: not measured
  Timing compared, builtIn;
  double comparedOverBuiltIn = 0.0;  // median of per-round ratios
  bool agrees = false;               // the same results after the rounds
};

// Warm-up rounds of a comparison, before its timed ones.
inline constexpr int kComparisonWarmup = 2;

// The words of a SPIR-V file; engine::InputError when it cannot be read or is
// not SPIR-V.
std::vector<uint32_t> readSpirvFile(const std::string& file);

// `file`'s kernel (times[1]) against the built-in one (times[0]).
Comparison compared(const std::string& file, const std::vector<std::vector<double>>& times, bool agrees);

}  // namespace bench
