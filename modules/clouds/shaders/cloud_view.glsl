// The host's view as the clouds' shaders use it (CloudViewUniforms): view
// rays, the distance to the host's depth for either depth convention, and
// the haze that fades distant clouds. Expects `view` (CloudViewUniforms).
#ifndef CLOUD_VIEW_GLSL
#define CLOUD_VIEW_GLSL

// The view ray through `uv` (0..1 across the target, y down), not normalised:
// from the near plane's point towards the far plane's. With an infinite far
// plane the far point has w = 0 and the difference below still holds.
vec3 viewRayScaled(vec2 uv) {
  vec4 near = view.inverseViewProjection * vec4(uv * 2.0 - 1.0, view.depth.x, 1.0);
  vec4 far = view.inverseViewProjection * vec4(uv * 2.0 - 1.0, view.depth.y, 1.0);
  return far.xyz * near.w - near.xyz * far.w;
}

vec3 viewRay(vec2 uv) { return normalize(viewRayScaled(uv)); }

// Whether the host drew nothing at this depth (it holds the far plane's depth).
bool isFarDepth(float depth) { return view.depth.z != 0.0 ? depth <= view.depth.y : depth >= view.depth.y; }

// How far along the camera's forward axis what the host drew at depth
// `depth` lies, +inf for nothing: exact for any perspective projection
// (clip w = +-view z), standard or reversed, finite or infinite.
float forwardDistance(float depth) {
  if (isFarDepth(depth)) return 1.0 / 0.0;
  return view.depthToDistance.y / (depth + view.depthToDistance.x);
}

// Aerial perspective: how much of what lies `distance` metres away, at
// height `height`, the haze replaces (thinner aloft).
float hazeAmount(float distance, float height) {
  return 1.0 - exp(-distance * view.hazeZenith.w * exp(-max(height, 0.0) * view.hazeHorizon.w));
}

// The haze's radiance along unit direction `dir`: horizon to zenith, as
// up^0.45 (fitted in square roots, which lavapipe takes far faster than pow).
vec3 hazeRadiance(vec3 dir) {
  float u = clamp(dir.y, 0.0, 1.0), s2 = sqrt(u), s4 = sqrt(s2);
  float t = 1.006662 * s2 + 0.078262 * s4 - 0.087035 * u;
  return mix(view.hazeHorizon.rgb, view.hazeZenith.rgb, t);
}

#endif

// The march-resolution pixel (its corner) this fragment of a march target stands for (view.marchPixels).
vec2 marchPixel() { return floor(gl_FragCoord.xy) * view.marchPixels.x + view.marchPixels.yz; }
