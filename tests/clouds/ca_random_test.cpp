// The two-stage random events (shared/clouds_interface.h): each voxel fires
// with probability threshold / 2^32, independently of its neighbours, and
// the GPU's whole-word candidate masks equal the CPU's voxel-by-voxel ones.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "modules/clouds/sim/probability_field.h"
#include "shared/clouds_interface.h"

namespace clouds {
namespace {

using shared::caCandidates;
using shared::caFires;

TEST(CaRandom, CandidateLevelsKeepEveryThresholdWithinRange) {
  EXPECT_EQ(candidateLevels(thresholdUnit(1.0)), 0u);
  EXPECT_EQ(candidateLevels(thresholdUnit(0.5)), 1u);
  EXPECT_EQ(candidateLevels(thresholdUnit(0.05)), 4u);   // 2^-4 = 0.0625 >= 0.05 > 2^-5
  EXPECT_EQ(candidateLevels(thresholdUnit(0.001)), 9u);  // 2^-9 = 0.00195 >= 0.001 > 2^-10
  EXPECT_EQ(candidateLevels(thresholdUnit(1e-9)), shared::kMaxCandidateLevels);
  EXPECT_EQ(candidateLevels(0), shared::kMaxCandidateLevels);
  for (double p : {1.0, 0.7, 0.25, 0.1, 0.01, 1e-4}) {
    const uint32_t unit = thresholdUnit(p), levels = candidateLevels(unit);
    EXPECT_LE(uint64_t{255} * unit, uint64_t{1} << (32 - levels)) << p;
    if (levels < shared::kMaxCandidateLevels) {
      EXPECT_GT(uint64_t{255} * unit, uint64_t{1} << (31 - levels)) << p;  // and no more levels would do
    }
  }
}

TEST(CaRandom, StoppingEarlyGivesTheMaskOfAllLevels) {
  const uint32_t wordKey = shared::caWordKey(shared::caStepKey(7, 3));
  for (uint32_t word = 0; word < 2000; ++word) {
    const uint32_t need = shared::caHash(word * 977u + 1u);
    uint32_t all = ~0u, perBit = 0;
    for (uint32_t level = 0; level < 9; ++level)
      all &= shared::caHash(((word * shared::kStreamCount + shared::kStreamHum) * shared::kMaxCandidateLevels + level) ^ wordKey);
    for (uint32_t bit = 0; bit < 32; ++bit)
      if (caCandidates(need & (1u << bit), wordKey, word, shared::kStreamHum, 9) != 0) perBit |= 1u << bit;
    ASSERT_EQ(caCandidates(need, wordKey, word, shared::kStreamHum, 9), need & all) << word;
    ASSERT_EQ(perBit, need & all) << word;
  }
}

TEST(CaRandom, FourWordsAtOnceGiveEachWordsMask) {
  // The GPU step takes a group's four words together (caCandidates4), with
  // early exit only once all four are empty; each word must still get its own mask.
  const uint32_t wordKey = shared::caWordKey(shared::caStepKey(11, 5));
  for (uint32_t group = 0; group < 2000; ++group) {
    const glm::uvec4 words = glm::uvec4(4 * group) + glm::uvec4(0, 1, 2, 3);
    // Some words need nothing, so the early exit is exercised with mixed lanes.
    glm::uvec4 need(shared::caHash(group), group % 3 == 0 ? 0u : ~0u, shared::caHash(group + 99u) & 0x0f0f0f0fu, 1u << (group % 32));
    for (uint32_t levels : {0u, 1u, 3u, 9u, shared::kMaxCandidateLevels}) {
      const glm::uvec4 masks = shared::caCandidates4(need, wordKey, words, shared::kStreamExt, levels);
      for (int j = 0; j < 4; ++j)
        ASSERT_EQ(masks[j], caCandidates(need[j], wordKey, words[j], shared::kStreamExt, levels)) << group << " " << j;
    }
  }
}

// Fires the stream at every voxel of `words` words with one threshold.
struct Counts {
  double fired = 0, pairs = 0, voxels = 0;
};
Counts fireEverywhere(uint32_t threshold, uint32_t levels, uint32_t words) {
  const uint32_t stepKey = shared::caStepKey(11, 42), wordKey = shared::caWordKey(stepKey);
  Counts c;
  for (uint32_t word = 0; word < words; ++word) {
    const uint32_t candidates = caCandidates(~0u, wordKey, word, shared::kStreamAct, levels);
    uint32_t fired = 0;
    for (uint32_t bit = 0; bit < 32; ++bit)
      if ((candidates >> bit & 1u) != 0 && caFires(stepKey, word * 32 + bit, shared::kStreamAct, levels, threshold))
        fired |= 1u << bit;
    c.fired += std::popcount(fired);
    c.pairs += std::popcount(fired & (fired >> 1));  // neighbours along x both firing
    c.voxels += 32;
  }
  return c;
}

TEST(CaRandom, EachVoxelFiresWithItsProbabilityIndependently) {
  for (double p : {0.6, 0.2, 0.05, 0.01, 0.001}) {
    const uint32_t unit = thresholdUnit(p), levels = candidateLevels(unit);
    for (uint32_t code : {255u, 100u}) {
      const double expected = double(code * unit) / 4294967296.0;
      const Counts c = fireEverywhere(code * unit, levels, 1u << 15);  // 2^20 voxels
      const double sigma = std::sqrt(expected * (1 - expected) / c.voxels);
      EXPECT_NEAR(c.fired / c.voxels, expected, 5 * sigma) << "p " << p << " code " << code;
      // Independence: x neighbours fire together at the product of their rates.
      const double pairExpected = expected * expected, pairSigma = std::sqrt(pairExpected / (c.voxels * 31 / 32));
      EXPECT_NEAR(c.pairs / (c.voxels * 31 / 32), pairExpected, 5 * pairSigma + 1e-7) << "p " << p << " code " << code;
    }
  }
}

}  // namespace
}  // namespace clouds
