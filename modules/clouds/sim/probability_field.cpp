#include "modules/clouds/sim/probability_field.h"

#include <algorithm>
#include <cmath>

#include "shared/clouds_interface.h"

namespace clouds {

uint32_t thresholdUnit(double p) {
  // 255 * unit must stay below 2^32.
  return static_cast<uint32_t>(std::min(std::floor(p * 4294967296.0 / 255.0), 16843009.0));
}

uint32_t candidateLevels(uint32_t unit) {
  const uint64_t largest = uint64_t{255} * unit;
  uint32_t levels = 0;
  while (levels < shared::kMaxCandidateLevels && largest <= (uint64_t{1} << (31 - levels))) ++levels;
  return levels;
}

uint32_t ProbabilityField::humLevels() const { return candidateLevels(humUnit); }
uint32_t ProbabilityField::actLevels() const { return candidateLevels(actUnit); }
uint32_t ProbabilityField::extLevels() const { return candidateLevels(extUnit); }
uint32_t ProbabilityField::packedLevels() const {
  return humLevels() << (8 * shared::kStreamHum) | actLevels() << (8 * shared::kStreamAct) |
         extLevels() << (8 * shared::kStreamExt);
}

ProbabilityField ProbabilityField::build(const CaConfig& config) {
  const GridSize& size = config.size;
  ProbabilityField field;
  field.size = size;
  field.growth.assign(size.voxels(), 0);
  field.extinction.assign(size.voxels(), 0);
  field.humUnit = thresholdUnit(config.probabilities.humidity);
  field.actUnit = thresholdUnit(config.probabilities.activation);
  field.extUnit = thresholdUnit(config.probabilities.extinction);
  const double boost = config.probabilities.extinctionTopBoost;
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        const double p[3] = {(x + 0.5) / size.x, (y + 0.5) / size.y, (z + 0.5) / size.z};
        double seed = 0.0, ramp = 0.0;
        for (const Ellipsoid& e : config.shape) {
          double d = 0.0;
          for (int a = 0; a < 3; ++a) {
            const double t = (p[a] - e.center[a]) / e.radii[a];
            d += t * t;
          }
          if (d >= 1.0) continue;
          const double s = std::exp(-d);
          if (s > seed) {
            seed = s;
            const double height = std::clamp((p[1] - e.center[1]) / e.radii[1], 0.0, 1.0);
            ramp = (1.0 + boost * height) / (1.0 + boost);
          }
        }
        if (seed == 0.0) continue;
        const std::size_t v = size.index(x, y, z);
        field.growth[v] = static_cast<uint8_t>(std::max(1L, std::lround(255.0 * seed)));
        field.extinction[v] = static_cast<uint8_t>(std::lround(255.0 * (1.0 - seed) * ramp));
      }
  return field;
}

}  // namespace clouds
