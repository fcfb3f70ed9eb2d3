#pragma once
// Per-voxel random-event thresholds, computed once on the CPU (in double)
// and shared by both backends, so they agree bit for bit: an event of stream
// s fires when caRandom(...) < code_s(voxel) * unit_s.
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
};

// The threshold unit for a code of 255 to mean probability `p` (exactly 0 for p = 0).
uint32_t thresholdUnit(double p);

}  // namespace clouds
