// Temporal reprojection's resolve (docs/clouds_rendering.md, "Temporal
// reprojection"): this frame marched one pixel of each n x n block into a
// sparse image; every other pixel takes the last frame's resolved image where
// this pixel's clouds were then, clamped to the colours this frame's sparse
// samples around it span (history that disagrees with what is there now, from
// a disocclusion, a moving sun or something the host drew in front, is pulled
// to them; less tightly in a still view, which keeps its detail). A freshly
// marched pixel that agrees with its clamped history mixes its sample into it,
// so the march's jitter averages out over frames; one that does not (the
// cloud changed since the pixel was last marched) takes its sample, as
// history of n x n frames ago would lag the CA's evolution. Without history
// (the first frame, a resize) pixels are interpolated from the sparse samples.
// Included by cloud_resolve.frag.glsl and, defining CLOUD_RESOLVE_ONTO_SCENE,
// cloud_resolve_onto_scene.frag.glsl: at full resolution the resolved clouds
// are also blended onto the scene's colour (dst = src.rgb + src.a * dst), a
// second attachment, instead of a composite pass after; without it, the
// second attachment holds each pixel's scene distance for the composite
// (cloud_composite_gathered.frag.glsl).
#include "shared/cloud_render_interface.h"

layout(set = 0, binding = 0) uniform View { CloudViewUniforms view; };
layout(set = 0, binding = 1) uniform sampler2D sparseColor;  // rgb radiance, a transmittance (nearest)
layout(set = 0, binding = 2) uniform sampler2D sparseDepth;  // premultiplied kilometres (nearest)
layout(set = 0, binding = 3) uniform sampler2D history;      // the last frame's resolved image (linear, clamp)
#ifndef CLOUD_RESOLVE_ONTO_SCENE
layout(set = 0, binding = 4) uniform sampler2D sceneDepth;   // the host's full-resolution depth (nearest)
#endif
layout(push_constant) uniform Push { ResolvePush pc; };
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;
#ifdef CLOUD_RESOLVE_ONTO_SCENE
layout(location = 1) out vec4 outScene;
#else
layout(location = 1) out float outSceneDistance;  // m, +inf where the host drew nothing
#endif
#include "cloud_view.glsl"

ivec2 sparseSize() { return ivec2(pc.sizes.zw); }
vec4 sparseAt(ivec2 texel) { return texelFetch(sparseColor, clamp(texel, ivec2(0), sparseSize() - 1), 0); }

// How far along this pixel's ray its clouds are (metres): sample `texel`'s opacity-weighted depth (its colour
// is `color`), or far away where it saw no cloud (there only the camera's turn moves the history, not its travel).
float cloudDistance(ivec2 texel, vec4 color) {
  float opacity = 1.0 - color.a;
  return opacity > 1e-3 ? texelFetch(sparseDepth, clamp(texel, ivec2(0), sparseSize() - 1), 0).r / opacity * kCloudDepthUnit : 1e5;
}

// The share of a fresh sample against its history: pc.params.x where they agree, all of it from a change of
// pc.params.z of the brighter one's radiance (the alpha, a transmittance, on the scale of 1) on; dim pixels
// are judged against a floor, where the jitter's noise is as large as what they hold.
float freshWeight(vec4 current, vec4 past) {
  vec3 brighter = max(max(current.rgb, past.rgb), vec3(0.0)), d = abs(current.rgb - past.rgb);
  float scale = max(max(brighter.r, brighter.g), brighter.b) + 0.05;
  float change = max(max(max(d.r, d.g), d.b) / scale, abs(current.a - past.a));
  return mix(pc.params.x, 1.0, clamp(change / pc.params.z, 0.0, 1.0));
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  int n = pc.pattern.x;
  // Sparse texel k holds pixel n k + offset: this pixel sits at texel coordinate s.
  vec2 s = vec2(pixel - pc.pattern.yz) / float(n);
  ivec2 below = ivec2(floor(s)), nearest = ivec2(round(s));
  vec2 f = s - vec2(below);
  // The 3 x 3 sparse samples around the nearest (its own at [1][1]): their range clamps the history, and the
  // four of them around the pixel (below: the nearest or one less on each axis) interpolate it without history.
  vec4 around[3][3];
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) around[y][x] = sparseAt(nearest + ivec2(x - 1, y - 1));
  vec4 current = around[1][1], lowest = current, highest = current;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      lowest = min(lowest, around[y][x]);
      highest = max(highest, around[y][x]);
    }
  // Selected, not indexed: an array indexed at run time lives in private memory on lavapipe.
  bvec2 before = lessThan(below, nearest);
  vec4 rows[3];
  for (int y = 0; y < 3; ++y)
    rows[y] = mix(before.x ? around[y][0] : around[y][1], before.x ? around[y][1] : around[y][2], f.x);
  vec4 spatial = mix(before.y ? rows[0] : rows[1], before.y ? rows[1] : rows[2], f.y);
  bool fresh = all(equal(vec2(nearest), s));

  // Where this pixel's clouds were on the last frame's screen.
  vec2 here = (vec2(pixel) + 0.5) / pc.sizes.xy;
  vec3 point = view.cameraPosition.xyz + viewRay(here) * cloudDistance(nearest, current);
  vec4 clip = pc.previousViewProjection * vec4(point, 1.0);
  vec2 there = clip.xy / clip.w * 0.5 + 0.5;
  bool tracked = pc.pattern.w != 0 && clip.w > 0.0 && all(greaterThanEqual(there, vec2(0.0))) && all(lessThanEqual(there, vec2(1.0)));
  // History is clamped to the samples around: tightly where it moved on screen (by half a pixel or more:
  // fully) or the sun moved; in a still view to a box half as wide again, which keeps the fine detail the
  // samples around a pixel need not span and still drops what is gone (something the host drew in front).
  float moved = max(clamp(length((there - here) * pc.sizes.xy) / 0.5, 0.0, 1.0), pc.params.y);
  // A pixel beyond the outermost samples (a border row or column of the screen) lies outside the span of the
  // samples around it, which are all on one side: their range says nothing of it, and in a still view clamping to
  // it made the border of a cloud cut by the screen's edge flicker between its history and its neighbours' colour.
  // Where the history moved, the tight clamp stays (what the border uncovers is no longer there).
  bool beyondSamples = any(lessThan(s, vec2(0.0))) || any(greaterThan(s, vec2(sparseSize() - 1)));
  vec4 margin = beyondSamples ? vec4(1e30 * (1.0 - moved)) : 0.5 * (1.0 - moved) * (highest - lowest);
  vec4 past = clamp(texture(history, there), lowest - margin, highest + margin);
  if (!tracked) outColor = fresh ? current : spatial;
  else outColor = fresh ? mix(past, current, freshWeight(current, past)) : past;
#ifdef CLOUD_RESOLVE_ONTO_SCENE
  outScene = outColor;
#else
  // At the texel centre the composite reads: the full-resolution texel nearest it, as the march saw it.
  outSceneDistance = forwardDistance(texture(sceneDepth, (vec2(pixel) + 0.5) * pc.texel.xy).r);
#endif
}
