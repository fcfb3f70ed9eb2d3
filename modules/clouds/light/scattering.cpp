#include "modules/clouds/light/scattering.h"

#include <algorithm>
#include <cmath>

#include "engine/core/input_error.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

double henyeyGreenstein(double cosTheta, double g) {
  const double limit = static_cast<double>(shared::kMaxPhaseG);
  g = std::clamp(g, -limit, limit);
  cosTheta = std::clamp(cosTheta, -1.0, 1.0);
  const double denominator = 1.0 + g * g - 2.0 * g * cosTheta;
  return (1.0 - g * g) / (4.0 * M_PI * denominator * std::sqrt(denominator));
}

double Phase::evaluate(double cosTheta) const {
  return (1.0 - weight2) * henyeyGreenstein(cosTheta, g1) + weight2 * henyeyGreenstein(cosTheta, g2);
}

MultipleScattering MultipleScattering::octavesModel() {
  MultipleScattering m;
  m.model = ScatteringModel::Octaves;
  m.attenuation = m.contribution = m.eccentricity = 0.5;
  return m;
}

MultipleScattering MultipleScattering::escapeModel() {
  MultipleScattering m;
  m.model = ScatteringModel::Escape;
  m.attenuation = 0.55;
  m.contribution = 2.4;
  m.eccentricity = 0.0;
  m.escape = 0.15;
  return m;
}

double diffusionDecay(double albedo, double g) { return std::sqrt(3.0 * (1.0 - albedo) * std::max(0.0, 1.0 - albedo * g)); }

double MultipleScattering::octavePower(int octave) const {
  if (model == ScatteringModel::Octaves || octave == 0) return octave;
  return shared::escapeOctavePower(static_cast<uint32_t>(octave), static_cast<uint32_t>(octaves));
}

double MultipleScattering::octaveExponent(int octave, double albedo, double g) const {
  if (octave == 0) return 1.0;
  const double scale = escapes() ? shared::escapeDecayScale(static_cast<float>(diffusionDecay(albedo, g))) : 1.0;
  return scale * std::pow(attenuation, octavePower(octave));
}

double MultipleScattering::octaveWeight(int octave, double albedo) const {
  if (model == ScatteringModel::Octaves || octave == 0) return std::pow(contribution, octave);
  return std::pow(albedo * contribution, octavePower(octave)) * shared::escapeOctaveShare(static_cast<uint32_t>(octaves));
}

double MultipleScattering::octaveAsymmetry(int octave) const { return std::pow(eccentricity, octavePower(octave)); }

double powerOfShare(double x, double e) { return std::exp2(e * std::log2(std::max(x, 1e-30))); }

double escapeSkyExponent(double albedo, double g) { return static_cast<double>(shared::kEscapeSkyDecay) * diffusionDecay(albedo, g); }

double escapeSkyLight(double visibility, double albedo, double g) {
  return visibility + (1.0 - visibility) * powerOfShare(visibility, escapeSkyExponent(albedo, g));
}

Scattering Scattering::octavesModel() {
  Scattering s;
  s.multiple = MultipleScattering::octavesModel();
  s.ambient = 0.6;
  return s;
}

double Scattering::forwardFraction() const {
  if (multiple.escapes()) return 0.0;
  return std::min(1.0, phase.evaluate(1.0) * forwardSolidAngle);
}

void Scattering::validate(const std::string& where) const {
  auto check = [&](double value, double low, double high, const char* name, const char* why) {
    if (!(value >= low && value <= high))
      throw engine::InputError(where + ": " + name + " = " + std::to_string(value) + " is outside [" +
                               std::to_string(low) + ", " + std::to_string(high) + "]: " + why);
  };
  check(extinction, 0.0, 1e6, "extinction", "per metre at density 1");
  check(albedo, 0.0, 1.0, "albedo", "above 1 a cloud would create light");
  check(ambient, 0.0, 100.0, "ambient", "a scale of the sky light");
  check(forwardSolidAngle, 0.0, 4.0 * M_PI, "forward_solid_angle", "a solid angle in steradians");
  check(phase.g1, -1.0, 1.0, "phase_g", "HG asymmetry (|g| is clamped to 0.999)");
  check(phase.g2, -1.0, 1.0, "phase_g2", "HG asymmetry (|g| is clamped to 0.999)");
  check(phase.weight2, 0.0, 1.0, "phase_weight2", "the share of the second lobe");
  check(multiple.octaves, 1, static_cast<int>(shared::kMaxScatteringOctaves), "octaves", "multiple-scattering octaves (1: single scattering)");
  check(multiple.attenuation, 0.0, 1.0, "ms_attenuation", "extinction scale per octave");
  // The escape model's weights are (albedo b)^i: b up to 4 (its octaves are damped by the escape factor).
  check(multiple.contribution, 0.0, multiple.escapes() ? 4.0 : 1.0, "ms_contribution", "weight per octave");
  check(multiple.eccentricity, 0.0, 1.0, "ms_eccentricity", "phase asymmetry scale per octave");
  check(multiple.escape, 0.0, 100.0, "ms_escape", "the escape exponent beta (0: no escape)");
  check(multiple.orders, 0.0, 10.0, "ms_orders", "the scattering orders' weight");
}

}  // namespace clouds
