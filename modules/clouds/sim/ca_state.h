#pragma once
// The automaton's state on the CPU, one byte per voxel and variable: the
// plain form the CPU oracle steps, the .npy files hold and the GPU's
// bit-packed form is checked against.
#include <cstdint>
#include <vector>

#include "modules/clouds/sim/ca_config.h"
#include "modules/clouds/sim/probability_field.h"

namespace clouds {

struct CaState {
  GridSize size;
  std::vector<uint8_t> hum, act, cld, ext, timer;  // 0/1, and the timer's remaining steps

  explicit CaState(GridSize gridSize = {});
  bool operator==(const CaState&) const = default;
  double cloudFraction() const;  // share of voxels with cld = 1
};

// Section 2.3: inside the shape hum and act random (act only where hum), or
// Dobashi's thresholds; cld = ext = 0; outside everything 0.
CaState initialState(const CaConfig& config, const ProbabilityField& field);

}  // namespace clouds
