#pragma once
// The optics of a cloud: extinction, albedo and the Henyey-Greenstein phase
// function (Fan et al. 2014 eq. 13), one or two lobes, and the forward
// fraction of Harris's multiple forward scattering (eqs. 9-12).
//
// Normalisation: every phase function here integrates to 1 over the sphere
// (eq. 13 as printed, with its 1 / 4 pi). Eq. 12 scatters g = f I lambda / 4 pi
// with f = albedo tau p; Harris writes p normalised to 4 pi (p = 1 for
// isotropic), so p lambda / 4 pi there equals our p(0) lambda: the share of a
// step's scattered light that stays in the forward cone of solid angle lambda.
#include <string>

namespace clouds {

// (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5), with |g| clamped to kMaxPhaseG.
double henyeyGreenstein(double cosTheta, double g);

struct Phase {
  double g1 = 0.3;      // the paper's value
  double g2 = 0.8;      // a second, forward lobe (silver lining)
  double weight2 = 0.0; // 0: one lobe
  double evaluate(double cosTheta) const;
};

// Wrenninge et al.'s octaves approximate the light that scatters many times
// (what keeps thick clouds white): octave i uses extinction a^i, phase
// asymmetry c^i g and weight b^i; octaves = 1 is plain single scattering of
// the light volume, the paper's model.
struct MultipleScattering {
  int octaves = 3;
  double attenuation = 0.5;   // a
  double contribution = 0.5;  // b
  double eccentricity = 0.5;  // c
};

struct Scattering {
  double extinction = 0.04;          // per metre at density 1
  double albedo = 0.95;              // single-scattering albedo, in [0, 1]
  double ambient = 0.6;              // scale of the sky's ambient light
  double forwardSolidAngle = 0.4;    // lambda of eq. 12, steradians
  Phase phase;
  MultipleScattering multiple;

  // min(1, p(0) lambda): never more than all of it, so light never grows.
  double forwardFraction() const;
  // Throws engine::InputError naming the parameter when a value is outside
  // the range where the model holds (albedo > 1 would create light).
  void validate(const std::string& where) const;
};

}  // namespace clouds
