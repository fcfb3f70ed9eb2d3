// What both light-volume kernels share (see modules/clouds/light/light_volume.h):
// light travels from slice to slice along the step, each segment multiplying
// it by T + albedo (1 - T) F with the segment's density sampled at its
// midpoint; lightVolumeCpu() is the reference of both. Two lights at once: x with the light outside the box that the
// sunlit map says (the shadow of the clouds between this one and the sun; a
// 1x1 map of 1 when none), what the march lights the cloud with; y with 1
// outside, the cloud's own share, what it casts on the ground and on other
// clouds (so that a product of the clouds' shares counts each cloud once).
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(set = 0, binding = 0) uniform sampler3D densityPairs;  // linear, transparent-black border
layout(set = 0, binding = 3) uniform sampler2D sunlitMap;     // linear, clamp to edge
layout(push_constant) uniform Push { LightSweepPush pc; };
// The density samples of a step's segment (lightStepSamples), 1 to kMaxLightStepSamples: a specialization
// constant, as lavapipe samples a texture on both sides of a branch.
layout(constant_id = 0) const uint kStepSamples = 1u;

// The axes a, b, c are push constants: a vector indexed by one would live in
// private memory on lavapipe, so components are picked by one-hot masks.
ivec3 oneHot(int axis) { return ivec3(equal(ivec3(axis), ivec3(0, 1, 2))); }
int along(ivec3 v, ivec3 axis) { return v.x * axis.x + v.y * axis.y + v.z * axis.z; }
float along(vec3 v, ivec3 axis) { return dot(v, vec3(axis)); }

ivec3 size, strides, eA, eB, eC;  // grid, index strides of x, y, z; one-hot a, b, c
int sizeB, sizeC;

void setUpAxes() {
  size = ivec3(pc.size.xyz);
  strides = ivec3(1, size.x, size.x * size.y);
  eA = oneHot(int(pc.axes.x));
  eB = oneHot(int(pc.axes.y));
  eC = oneHot(int(pc.axes.z));
  sizeB = along(size, eB);
  sizeC = along(size, eC);
}

// The slice index of the k-th slice the sweep visits.
int sliceOfStep(int k) { return pc.axes.w != 0u ? k : along(size, eA) - 1 - k; }

// The cell at (slice, u, v) of axes (a, b, c).
ivec3 cellAt(int sliceIndex, ivec2 uv) { return sliceIndex * eA + uv.x * eB + uv.y * eC; }
bool insideSlice(ivec2 uv) { return uv.x >= 0 && uv.y >= 0 && uv.x < sizeB && uv.y < sizeC; }

// The light arriving from outside the box at point p (light cells).
float sunlitAt(vec3 p) {
  return textureLod(sunlitMap, vec2(dot(pc.sunlitU.xyz, p) + pc.sunlitU.w, dot(pc.sunlitV.xyz, p) + pc.sunlitV.w), 0.0).r;
}

// A cell's texel of the light image (kLightFormat): the two lights, then 0, 0 until the escape model's
// visibility pass (light_visibility.comp.glsl) writes the visibility and log2 of the first light, which that
// model's march interpolates: the light falls exponentially into a cloud, so its logarithm is close to linear
// between cells where the light itself is not, and interpolating the light would brighten the sunlit skin the
// eye sees.
vec4 lightTexel(vec2 light) { return vec4(light, 0.0, 0.0); }

// Corners (0, 0), (1, 0), (0, 1), (1, 1) at fractions f.
vec2 bilinear(vec2 c00, vec2 c10, vec2 c01, vec2 c11, vec2 f) { return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y); }

// What the segment from a point's predecessor to the point lets through, with what it scatters
// forwards; its density the mean of kStepSamples samples evenly spaced along it (one: its midpoint, point +
// step / 2; light cells).
float segmentFactor(vec3 point) {
  float density = 0.0;
  for (uint s = 0u; s < kStepSamples; ++s) {
    vec3 uvw = densityCoordinates((point + (float(s) + 0.5) / float(kStepSamples) * pc.step.xyz + 0.5) / vec3(size), pc.orientation.x);
    density += blendDensityPair(textureLod(densityPairs, uvw, 0.0).rg, pc.optics.w);
  }
  density /= float(kStepSamples);
  float transmittance = exp(-pc.optics.x * density * pc.step.w);
  return transmittance + pc.optics.y * (1.0 - transmittance) * pc.optics.z;
}
