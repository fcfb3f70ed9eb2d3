#pragma once
// The continuous density of Dobashi et al. 2000, on the CPU: cld smoothed in
// space by a field-function kernel, and blended in time between the last two
// CA states. The GPU kernels (density_gpu.h) compute the same numbers.
#include <cstdint>
#include <vector>

#include "modules/clouds/sim/ca_state.h"

namespace clouds {

struct KernelTap {
  int dx, dy, dz;
  float weight;
};

// Offsets with |d| <= radius, weighted by the field function
// w(q) = 1 - 22/9 q^2 + 17/9 q^4 - 4/9 q^6 with q = |d| / (radius + 1);
// radius 0 is the binary field.
struct DensityKernel {
  uint32_t radius = 0;
  std::vector<KernelTap> taps;
  float inverseWeightSum = 1.0f;

  static constexpr uint32_t kMaxRadius = 4;
  // Throws engine::InputError for a radius above kMaxRadius.
  static DensityKernel make(uint32_t radius);
};

// density(v) = sum_taps w * cld(v + o) / sum_taps w, with out-of-grid terms dropped.
std::vector<float> smoothDensity(const CaState& state, const DensityKernel& kernel);
// (1 - a) previous + a current.
std::vector<float> blendDensity(const std::vector<float>& previous, const std::vector<float>& current, float a);

}  // namespace clouds
