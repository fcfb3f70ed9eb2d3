#include "modules/clouds/sim/density.h"

#include <cmath>
#include <stdexcept>

#include "engine/core/input_error.h"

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
  for (int d2 = 0; d2 <= r * r; ++d2) {
    const double q2 = d2 / (effective * effective);
    const auto w = static_cast<float>(1.0 - 22.0 / 9.0 * q2 + 17.0 / 9.0 * q2 * q2 - 4.0 / 9.0 * q2 * q2 * q2);
    KernelClass c{w, static_cast<uint32_t>(kernel.taps.size()), 0};
    for (int dz = -r; dz <= r; ++dz)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
          if (dx * dx + dy * dy + dz * dz == d2) kernel.taps.push_back({dx, dy, dz, w});
    c.tapCount = static_cast<uint32_t>(kernel.taps.size()) - c.firstTap;
    if (c.tapCount == 0) continue;  // no offset has this squared length
    kernel.classes.push_back(c);
    sum += static_cast<double>(w) * c.tapCount;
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
        for (const KernelClass& c : kernel.classes) {
          uint32_t cloudy = 0;
          for (uint32_t t = c.firstTap; t < c.firstTap + c.tapCount; ++t) {
            const KernelTap& tap = kernel.taps[t];
            const int px = x + tap.dx, py = y + tap.dy, pz = z + tap.dz;
            if (px < 0 || py < 0 || pz < 0 || px >= int(g.x) || py >= int(g.y) || pz >= int(g.z)) continue;
            cloudy += state.cld[g.index(px, py, pz)];
          }
          sum += c.weight * static_cast<float>(cloudy);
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
