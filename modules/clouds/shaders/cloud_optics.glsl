// Phase function and noise for the cloud shaders (mirrored in C++ by
// modules/clouds/light/scattering.cpp and render/raymarch_cpu.cpp).
#ifndef CLOUD_OPTICS_GLSL
#define CLOUD_OPTICS_GLSL

// Henyey-Greenstein, integrating to 1 over the sphere; |g| clamped to kMaxPhaseG.
float henyeyGreenstein(float cosTheta, float g) {
  g = clamp(g, -kMaxPhaseG, kMaxPhaseG);
  float denominator = 1.0 + g * g - 2.0 * g * clamp(cosTheta, -1.0, 1.0);
  return (1.0 - g * g) / (4.0 * kPi * denominator * sqrt(denominator));
}

float phase(float cosTheta, vec4 lobes) {
  return mix(henyeyGreenstein(cosTheta, lobes.x), henyeyGreenstein(cosTheta, lobes.y), lobes.z);
}

// The escape model's (modules/clouds/light/scattering.h, where the C++ twins are).
// sqrt(3 (1 - albedo) (1 - albedo g)): how fast diffuse light dies away per unit optical depth.
float diffusionDecay(float albedo, float g) { return sqrt(3.0 * (1.0 - albedo) * max(0.0, 1.0 - albedo * g)); }

// x^e for x in [0, 1], also 1 at x = 0 and e = 0 (where pow is undefined).
float powerOfShare(float x, float e) { return exp2(e * log2(max(x, kMinLight))); }

// x^p for x >= 0, 1 at p = 0 (an octave's factors a^P, w^P, c^P: single scattering has P = 0, and pow(0, 0) is
// undefined in GLSL).
float octaveFactor(float x, float p) { return p == 0.0 ? 1.0 : pow(x, p); }

// The sky light (per unit of sky radiance) at a point of visibility v, `exponent` kEscapeSkyDecay times the
// diffusion decay: all of it for a cloud that only scatters (0), less the more the light that reaches the point
// through the cloud is absorbed.
float escapeSkyLight(float v, float exponent) { return v + (1.0 - v) * powerOfShare(v, exponent); }

// Jorge Jimenez's interleaved gradient noise, moved along by the frame index.
float interleavedGradientNoise(vec2 pixel, uint frame) {
  pixel += 5.588238 * float(frame % 64u);
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

// The march's step along a unit ray `direction` through cells of
// `cellsPerMetre`: 1 / samplesPerVoxel of a cell along the axis the ray
// crosses fastest, so a ray takes samplesPerVoxel samples per cell it
// advances along that axis, whatever the grid's aspect (a box twice as wide
// as high does not get twice the samples across its width).
float marchStepLength(vec3 direction, vec3 cellsPerMetre, float samplesPerVoxel) {
  vec3 rate = abs(direction) * cellsPerMetre;  // cells crossed per metre along each axis
  return 1.0 / (samplesPerVoxel * max(max(rate.x, rate.y), rate.z));
}

// Entry and exit distances of a ray against an axis-aligned box (t1 < t0: miss).
vec2 intersectBox(vec3 origin, vec3 direction, vec3 boxMin, vec3 boxMax) {
  vec3 inverse = 1.0 / direction;
  vec3 a = (boxMin - origin) * inverse, b = (boxMax - origin) * inverse;
  vec3 near = min(a, b), far = max(a, b);
  return vec2(max(max(near.x, near.y), near.z), min(min(far.x, far.y), far.z));
}

#endif
