#include "modules/clouds/sim/ca_state.h"

#include <numeric>

#include "shared/clouds_interface.h"

namespace clouds {

CaState::CaState(GridSize gridSize)
    : size(gridSize),
      hum(gridSize.voxels(), 0),
      act(gridSize.voxels(), 0),
      cld(gridSize.voxels(), 0),
      ext(gridSize.voxels(), 0),
      timer(gridSize.voxels(), 0) {}

double CaState::cloudFraction() const {
  const std::size_t clouds = std::accumulate(cld.begin(), cld.end(), std::size_t{0});
  return cld.empty() ? 0.0 : static_cast<double>(clouds) / static_cast<double>(cld.size());
}

CaState initialState(const CaConfig& config, const ProbabilityField& field) {
  CaState state(config.size);
  // A key no step uses (steps use caStepKey).
  const uint32_t key = shared::caHash(config.seed ^ 0xa511e9b3u);
  const uint32_t humThreshold = thresholdUnit(config.initial.humidity) * 255;
  const uint32_t actThreshold = thresholdUnit(config.initial.activation) * 255;
  for (uint32_t v = 0; v < state.size.voxels(); ++v) {
    if (!field.inside(v)) continue;
    const uint32_t rHum = shared::caRandom(key, v, shared::kStreamHum);
    const uint32_t rAct = shared::caRandom(key, v, shared::kStreamAct);
    const bool hum = config.initial.dobashiThresholds ? rHum < humThreshold : (rHum & 1u) != 0;
    const bool act = config.initial.dobashiThresholds ? rAct < actThreshold : (rAct & 1u) != 0;
    state.hum[v] = hum;
    state.act[v] = hum && act;
  }
  return state;
}

}  // namespace clouds
