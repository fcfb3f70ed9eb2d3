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
// radius 0 is the binary field. Taps of equal |d| share a weight, so both
// backends count the cloudy taps of each distance class and sum
// weight * count over the classes, in class order.
struct KernelClass {
  float weight = 0.0f;
  uint32_t firstTap = 0;
  uint32_t tapCount = 0;
};

struct DensityKernel {
  uint32_t radius = 0;
  std::vector<KernelTap> taps;       // sorted by distance
  std::vector<KernelClass> classes;  // by increasing distance
  float inverseWeightSum = 1.0f;

  static constexpr uint32_t kMaxRadius = 4;
  // Throws engine::InputError for a radius above kMaxRadius.
  static DensityKernel make(uint32_t radius);
};

// density(v) = sum_taps w * cld(v + o) / sum_taps w, with out-of-grid terms
// dropped, computed as sum_classes w_c * (cloudy taps of class c).
std::vector<float> smoothDensity(const CaState& state, const DensityKernel& kernel);
// (1 - a) previous + a current.
std::vector<float> blendDensity(const std::vector<float>& previous, const std::vector<float>& current, float a);

}  // namespace clouds
