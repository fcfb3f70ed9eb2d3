#include "modules/clouds/sim/ca_config.h"

#include <cmath>

#include "engine/core/input_error.h"
#include "shared/clouds_interface.h"

namespace clouds {

const char* ruleName(NeighbourRule rule) {
  switch (rule) {
    case NeighbourRule::Dobashi:
      return "dobashi";
    case NeighbourRule::DobashiWind:
      return "dobashi_wind";
    case NeighbourRule::Fan2014:
      return "fan2014";
  }
  return "?";
}

NeighbourRule parseRule(const std::string& name) {
  for (NeighbourRule rule : {NeighbourRule::Dobashi, NeighbourRule::DobashiWind, NeighbourRule::Fan2014})
    if (name == ruleName(rule)) return rule;
  throw engine::InputError("unknown rule '" + name + "' (expected dobashi, dobashi_wind or fan2014)");
}

std::vector<Ellipsoid> CaConfig::defaultShape() {
  return {
      {{0.5f, 0.36f, 0.5f}, {0.4f, 0.26f, 0.38f}},   // the body
      {{0.48f, 0.58f, 0.48f}, {0.22f, 0.3f, 0.22f}},  // a tower
      {{0.3f, 0.3f, 0.44f}, {0.22f, 0.18f, 0.24f}},   // shoulders
      {{0.7f, 0.32f, 0.56f}, {0.24f, 0.2f, 0.24f}},
  };
}

std::vector<uint32_t> Wind::ratesFixed(uint32_t layerCount) const {
  std::vector<uint32_t> rates(layerCount, 0);
  if (!enabled) return rates;
  for (uint32_t y = 0; y < layerCount; ++y) {
    const double t = layerCount > 1 ? static_cast<double>(y) / (layerCount - 1) : 0.0;
    const double cells = layers.empty() ? bottom + (top - bottom) * t : layers[y];
    rates[y] = static_cast<uint32_t>(std::lround(cells * 65536.0));
  }
  return rates;
}

void CaConfig::validate() const {
  auto fail = [](const std::string& what) { throw engine::InputError("cloud simulation: " + what); };
  if (size.x == 0 || size.y == 0 || size.z == 0) fail("grid size " + size.text() + " has an empty axis");
  if (size.x > 4096 || size.y > 4096 || size.z > 4096) fail("grid size " + size.text() + " exceeds 4096 on an axis");
  if (size.voxels() > (std::size_t{1} << 30)) fail("grid size " + size.text() + " has more than 2^30 voxels");
  if (extinctionDelay > (1u << shared::kMaxTimerBits) - 1)
    fail("t_ext = " + std::to_string(extinctionDelay) + " exceeds " + std::to_string((1u << shared::kMaxTimerBits) - 1));
  if (shape.empty()) fail("the shape has no ellipsoid");
  if (shape.size() > kMaxShapeEllipsoids)
    fail("the shape has " + std::to_string(shape.size()) + " ellipsoids, at most " + std::to_string(kMaxShapeEllipsoids));
  for (std::size_t i = 0; i < shape.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (!(shape[i].radii[a] > 0.0f) || !std::isfinite(shape[i].center[a]))
        fail("ellipsoid " + std::to_string(i) + " needs finite centres and positive radii");
  const auto probability = [&](double p, const char* name) {
    if (!(p >= 0.0 && p <= 1.0)) fail(std::string(name) + " = " + std::to_string(p) + " is not a probability in [0, 1]");
  };
  probability(probabilities.humidity, "p_hum");
  probability(probabilities.activation, "p_act");
  probability(probabilities.extinction, "p_ext");
  probability(initial.humidity, "initial humidity");
  probability(initial.activation, "initial activation");
  if (!(probabilities.extinctionTopBoost >= 0.0 && probabilities.extinctionTopBoost <= 100.0))
    fail("ext_top_boost must be in [0, 100]");
  if (wind.enabled) {
    if (!wind.layers.empty() && wind.layers.size() != size.y)
      fail("wind.layers has " + std::to_string(wind.layers.size()) + " values for " + std::to_string(size.y) + " layers");
    for (double v : wind.layers.empty() ? std::vector<double>{wind.bottom, wind.top} : wind.layers)
      if (!(v >= 0.0 && v <= 1.0)) fail("wind speeds must be in [0, 1] cells per step, got " + std::to_string(v));
  }
}

}  // namespace clouds
