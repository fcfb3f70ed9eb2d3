#pragma once
// The CPU oracle: the rules written out voxel by voxel, the way the paper
// states them. The GPU backend must match it bit for bit.
#include <array>
#include <cstdint>
#include <vector>

#include "modules/clouds/sim/ca_config.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/probability_field.h"

namespace clouds {

struct Offset {
  int x, y, z;
};
// The cells whose act (or ext) feeds f_act (f_ext) of a voxel, relative to it.
const std::vector<Offset>& neighbourOffsets(NeighbourRule rule);

class CpuAutomaton {
 public:
  CpuAutomaton(const CaConfig& config, const ProbabilityField& field);

  // state(t) -> state(t + 1); `step` is t (it keys the random numbers and the wind).
  void step(const CaState& in, CaState& out, uint32_t step) const;

 private:
  CaConfig config_;
  const ProbabilityField& field_;
  std::vector<uint32_t> windRates_;
};

}  // namespace clouds
