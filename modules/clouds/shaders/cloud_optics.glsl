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
