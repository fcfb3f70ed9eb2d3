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
  double meanCosine() const { return (1.0 - weight2) * g1 + weight2 * g2; }
};

// How the light that scatters more than once (what keeps thick clouds white)
// is approximated; both use Wrenninge et al.'s octaves, octave i seeing the
// light volume's transmittance raised to an exponent e_i, with phase
// asymmetry c^i g and weight w_i.
// - Octaves: on the paper's light volume (Harris's forward scattering, F > 0),
//   e_i = a^i, w_i = b^i; octaves = 1 is the paper's model (single scattering
//   of that volume). The sky light is the ambient term times a height ramp.
// - Escape (fitted to a path tracer: docs/clouds_rendering.md):
//   octave 0 is single scattering of the plain transmittance (F = 0); the
//   others, e_i = s a^P and w_i = (albedo b)^P (with P spread over [1, 2]:
//   octavePower; fitted with octaves = 3), are scaled by 1 - V^beta,
//   V the cloud's visibility from the point (the mean of its transmittances
//   along the six axes, the light volume's third channel): light scattered
//   near a surface escapes through it. s = (kappa / kappa0)^k follows the
//   diffusion decay rate kappa = sqrt(3 (1 - albedo) (1 - albedo g)). The sky
//   light is V plus (1 - V) V^(beta_sky kappa): exactly the sky for a cloud
//   that only scatters, less where light is absorbed on the way in.
// - Orders (the default, fitted the same way): the escape model with the
//   scattering orders past the first added, `orders` times the light they
//   bring to a point from all around (light_orders.h): light that travels
//   around the cloud, which no function of the light along the line to the
//   sun gives. Its escape constants are fitted with the orders in place.
enum class ScatteringModel { Octaves, Escape, Orders };

struct MultipleScattering {
  ScatteringModel model = ScatteringModel::Orders;
  int octaves = 3;             // including single scattering (octave 0)
  double attenuation = 0.42;   // a
  double contribution = 0.64;  // b
  double eccentricity = 0.48;  // c
  double escape = 0.41;        // beta (Escape and Orders)
  double orders = 0.75;        // the scattering orders' weight (Orders only)

  // The octaves model with the parameters it was introduced with (a = b = c = 1/2).
  static MultipleScattering octavesModel();
  // The escape model with the constants fitted for it alone (a = 0.55, b = 2.4, c = 0, beta = 0.15).
  static MultipleScattering escapeModel();
  // Escape and Orders: octave 0 is single scattering of the plain transmittance, the others fade by 1 - V^beta,
  // the sky lights by the visibility (the light volume's third channel).
  bool escapes() const { return model != ScatteringModel::Octaves; }
  // The weight the march gives the light image's first channel as the scattering orders (0 but in Orders).
  double ordersWeight() const { return model == ScatteringModel::Orders ? orders : 0.0; }
  // Octave i's power P: its exponent is s a^P, its weight w^P, its asymmetry c^P g (i = 0: single
  // scattering, P = 0); P = i in the octaves model, spread over [1, 2] in the escape model.
  double octavePower(int octave) const;
  // Octave i's exponent of the light volume's transmittance and its weight (i = 0: single scattering); g is
  // the phase function's mean cosine.
  double octaveExponent(int octave, double albedo, double g) const;
  double octaveWeight(int octave, double albedo) const;
  double octaveAsymmetry(int octave) const;  // c^P, what scales the phase function's g
};

// sqrt(3 (1 - albedo) (1 - albedo g)): the rate (per unit optical depth) at
// which diffuse light dies away in a thick medium (g: the mean cosine).
double diffusionDecay(double albedo, double g);
// x^e for x in [0, 1], 1 at x = 0 and e = 0, as the shaders take it.
double powerOfShare(double x, double e);
// The escape model's sky light a unit of sky radiance gives at a point of visibility V, and the exponent of V in
// it (kEscapeSkyDecay times the diffusion decay), which the march shaders take from their uniforms.
double escapeSkyLight(double visibility, double albedo, double g);
double escapeSkyExponent(double albedo, double g);

struct Scattering {
  double extinction = 0.04;          // per metre at density 1
  double albedo = 0.95;              // single-scattering albedo, in [0, 1]
  double ambient = 1.0;              // scale of the sky's ambient light (the octaves model was tuned with 0.6)
  double forwardSolidAngle = 0.4;    // lambda of eq. 12, steradians (the octaves model only)
  Phase phase;
  MultipleScattering multiple;

  // min(1, p(0) lambda): never more than all of it, so light never grows; 0
  // in the escape model, whose light volume is the plain transmittance.
  double forwardFraction() const;
  // The octaves model with what it was introduced with: MultipleScattering::octavesModel and ambient 0.6.
  static Scattering octavesModel();
  // Throws engine::InputError naming the parameter when a value is outside
  // the range where the model holds (albedo > 1 would create light).
  void validate(const std::string& where) const;
};

}  // namespace clouds
