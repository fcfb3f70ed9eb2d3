#version 460
// Ray marches one cloud's box front to back (Fan et al. 2014 section 3):
// S = albedo * sigma * (p_HG(view, sun) * light * sun + ambient), integrated
// over each step as S (1 - T) / sigma (finite for any extinction), until the
// scene's depth or a transmittance cutoff. Output: premultiplied radiance and
// transmittance, composited as dst = src.rgb + src.a * dst.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(set = 0, binding = 0) uniform View { CloudViewUniforms view; };
layout(set = 0, binding = 1) uniform sampler3D densityPairs;
layout(set = 0, binding = 2) uniform sampler3D lightVolume;
layout(set = 0, binding = 3) uniform sampler2D sceneDepth;
// One flag per brick (density_support.h), through a uint texel view: on
// lavapipe a gather, where a storage-buffer load loops over the lanes.
layout(set = 0, binding = 4) uniform usamplerBuffer support;
// The orders model's sky orders X_sky (light_orders.h); the light volume again in the other models (never read).
layout(set = 0, binding = 5) uniform sampler3D skyOrders;
layout(push_constant) uniform Push { CloudDrawPush cloud; };
// Multiple-scattering octaves: a specialization constant, so the per-sample
// octave loop is unrolled with constant indices (a push-constant count made
// lavapipe run it as a loop over a private array, ~8% of the pass).
layout(constant_id = 0) const uint kOctaves = 3u;
// 1 when each octave halves the extinction (a = 1/2, the default): octave i's
// light^(a^i) is then the square root of octave i-1's, and lavapipe takes a
// square root far faster than a log2 and an exp2.
layout(constant_id = 1) const uint kHalvingOctaves = 0u;
// 1: the escape or orders model (scattering.h): octave 0 is single scattering
// of the plain transmittance, the others fade by 1 - V^beta near the surface,
// the sky lights by the visibility V (the light volume's third channel); the
// orders model adds its scattering orders (the first channel) weighted by
// cells.w (0 in the escape model, whose first channel is the light).
// 2: the orders model, whose sky lights by V + X_sky (skyOrders) instead of
// the escape model's term.
layout(constant_id = 2) const uint kEscapeModel = 0u;
#include "cloud_view.glsl"
#include "cloud_optics.glsl"
#include "cloud_sun_step.glsl"


// The march's sources: the cloud's own images.
void marchBegin() {}
bool marchBrickIsEmpty(ivec3 brick, ivec3 bricks) {
  return texelFetch(support, (brick.z * bricks.y + brick.y) * bricks.x + brick.x).x == 0u;
}
vec2 marchDensityPair(vec3 uvw) { return texture(densityPairs, uvw).rg; }
vec3 marchLightCells() { return vec3(textureSize(lightVolume, 0)); }
vec4 marchLightTexel(vec3 box) { return texture(lightVolume, box); }
float marchSunLogLight(vec3 box, vec4 sunStep, uint orientation, float blend) {
  return sunLogLight(lightVolume, densityPairs, box, sunStep, orientation, blend);
}
float marchSkyOrders(vec3 box) { return texture(skyOrders, box).r; }

#include "cloud_march_body.glsl"
