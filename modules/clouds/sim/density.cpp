#include "modules/clouds/sim/density.h"

#include <cmath>
#include <stdexcept>

#include "engine/scene/input_error.h"

namespace clouds {

DensityKernel DensityKernel::make(uint32_t radius) {
  if (radius > kMaxRadius)
    throw engine::InputError("density radius " + std::to_string(radius) + " exceeds the maximum of " +
                             std::to_string(kMaxRadius));
  DensityKernel kernel;
  kernel.radius = radius;
  const int r = static_cast<int>(radius);
  const double effective = radius + 1.0;
  double sum = 0.0;
  // z slowest, x fastest: the order both backends sum in.
  for (int dz = -r; dz <= r; ++dz)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int d2 = dx * dx + dy * dy + dz * dz;
        if (d2 > r * r) continue;
        const double q2 = d2 / (effective * effective);
        const double w = 1.0 - 22.0 / 9.0 * q2 + 17.0 / 9.0 * q2 * q2 - 4.0 / 9.0 * q2 * q2 * q2;
        kernel.taps.push_back({dx, dy, dz, static_cast<float>(w)});
        sum += static_cast<float>(w);
      }
  kernel.inverseWeightSum = static_cast<float>(1.0 / sum);
  return kernel;
}

std::vector<float> smoothDensity(const CaState& state, const DensityKernel& kernel) {
  const GridSize& g = state.size;
  std::vector<float> density(g.voxels());
  for (int z = 0; z < int(g.z); ++z)
    for (int y = 0; y < int(g.y); ++y)
      for (int x = 0; x < int(g.x); ++x) {
        float sum = 0.0f;
        for (const KernelTap& t : kernel.taps) {
          const int px = x + t.dx, py = y + t.dy, pz = z + t.dz;
          if (px < 0 || py < 0 || pz < 0 || px >= int(g.x) || py >= int(g.y) || pz >= int(g.z)) continue;
          sum += t.weight * static_cast<float>(state.cld[g.index(px, py, pz)]);
        }
        density[g.index(x, y, z)] = sum * kernel.inverseWeightSum;
      }
  return density;
}

std::vector<float> blendDensity(const std::vector<float>& previous, const std::vector<float>& current, float a) {
  if (previous.size() != current.size()) throw std::invalid_argument("blendDensity: sizes differ");
  std::vector<float> out(previous.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = previous[i] * (1.0f - a) + current[i] * a;
  return out;
}

}  // namespace clouds
