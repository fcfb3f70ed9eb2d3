// The analytic sky: a zenith-to-horizon gradient, a glow around the sun and
// the sun disk, view rays and aerial perspective. Shared by the sky pass, the
// terrain and any pass that composites into the sky (the clouds).
#ifndef SKY_MODEL_GLSL
#define SKY_MODEL_GLSL

// The direction of the view ray through `uv` (0..1 across the viewport), not
// normalised. With the infinite projection the far point is at infinity
// (w = 0), so this is linear across the screen: a vertex shader may compute
// it and let the rasteriser interpolate it.
vec3 viewRayScaled(vec2 uv, FrameUniforms frame) {
  // Reversed Z: depth 0 is infinitely far away.
  vec4 far = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, 0.0, 1.0);
  vec4 near = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
  return far.xyz * near.w - near.xyz * far.w;
}

// The unit direction of the view ray through `uv`.
vec3 viewRay(vec2 uv, FrameUniforms frame) { return normalize(viewRayScaled(uv, frame)); }

// Aerial perspective: how much of what lies `distance` metres away, at height
// `height`, is replaced by haze (height fog, thinner aloft).
float hazeAmount(float distance, float height, FrameUniforms frame) {
  return 1.0 - exp(-distance * frame.fog.x * exp(-max(height, 0.0) * frame.fog.y));
}

// Sky radiance seen along unit direction `dir` (no sun disk).
vec3 skyRadiance(vec3 dir, FrameUniforms frame) {
  vec3 sun = frame.sunDirection.xyz;
  float up = clamp(dir.y, -1.0, 1.0);
  // Horizon band thins upwards; below the horizon fade to a darker haze.
  // up^0.45 by a least-squares fit in sqrt(up), up^(1/4) and up (within 0.0022
  // on [0, 1]): two square roots cost lavapipe far less than pow.
  float u = max(up, 0.0), s2 = sqrt(u), s4 = sqrt(s2);
  float t = 1.006662 * s2 + 0.078262 * s4 - 0.087035 * u;
  vec3 sky = mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, t);
  sky = mix(sky, frame.skyHorizon.rgb * 0.55, smoothstep(0.0, -0.25, up));
  // Forward-scattering glow around the sun, stronger near the horizon.
  // cos^12 and cos^400 by repeated squaring: lavapipe's pow is a log2 and an exp2.
  float c = clamp(dot(dir, sun), 0.0, 1.0);
  float c2 = c * c, c4 = c2 * c2, c8 = c4 * c4, c16 = c8 * c8, c32 = c16 * c16, c64 = c32 * c32, c128 = c64 * c64;
  float glow = c8 * c4 * 0.35 + c128 * c128 * c128 * c16 * 2.0;
  float daylight = smoothstep(-0.12, 0.08, sun.y);
  return sky * mix(0.08, 1.0, daylight) + frame.sunRadiance.rgb * glow * 0.05 * daylight;
}

// The sun disk on top of the sky, with a soft limb.
vec3 sunDisk(vec3 dir, FrameUniforms frame) {
  float cosSun = dot(dir, frame.sunDirection.xyz);
  float cosRadius = frame.sunDirection.w;
  float edge = smoothstep(cosRadius - 0.00002, cosRadius + 0.00002, cosSun);
  return frame.sunRadiance.rgb * edge * 2000.0;
}

#endif
