#pragma once
// Per-voxel random-event thresholds, computed once on the CPU (in double)
// and shared by both backends, so they agree bit for bit: an event of stream
// s fires with probability code_s(voxel) * unit_s / 2^32, drawn in two stages
// (caCandidates, caFires in shared/clouds_interface.h) with levels_s.
#include <cstdint>
#include <vector>

#include "modules/clouds/sim/ca_config.h"

namespace clouds {

struct ProbabilityField {
  GridSize size;
  std::vector<uint8_t> growth;      // per voxel: round(255 seed), 0 outside the shape (drives hum and act)
  std::vector<uint8_t> extinction;  // per voxel: round(255 (1 - seed) ramp), 0 outside the shape
  uint32_t humUnit = 0;             // threshold per growth code step
  uint32_t actUnit = 0;
  uint32_t extUnit = 0;             // threshold per extinction code step

  static ProbabilityField build(const CaConfig& config);

  uint32_t humThreshold(std::size_t voxel) const { return growth[voxel] * humUnit; }
  uint32_t actThreshold(std::size_t voxel) const { return growth[voxel] * actUnit; }
  uint32_t extThreshold(std::size_t voxel) const { return extinction[voxel] * extUnit; }
  bool inside(std::size_t voxel) const { return growth[voxel] != 0; }
  // Candidate levels of each stream (candidateLevels of its unit), and packed as CaStepPush::thresholds.w.
  uint32_t humLevels() const;
  uint32_t actLevels() const;
  uint32_t extLevels() const;
  uint32_t packedLevels() const;
};

// The threshold unit for a code of 255 to mean probability `p` (exactly 0 for p = 0).
uint32_t thresholdUnit(double p);
// The most candidate levels L <= kMaxCandidateLevels for which every threshold
// of a stream, 255 * unit at most, stays within 2^(32 - L).
uint32_t candidateLevels(uint32_t unit);

}  // namespace clouds
