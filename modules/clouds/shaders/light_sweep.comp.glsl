#version 460
// One slice of the light volume (see modules/clouds/light/light_volume.h):
// light = light at the predecessor (bilinear in the previous slice) times
// T + albedo (1 - T) F for the segment between them, with the segment's
// density sampled at its midpoint. Mirrors lightVolumeCpu(). Two lights at
// once: x with the light outside the box that the sunlit map says (the
// shadow of the clouds between this one and the sun; a 1x1 map of 1 when
// none), what the march lights the cloud with; y with 1 outside, the cloud's
// own share, what it casts on the ground and on other clouds (so that a
// product of the clouds' shares counts each cloud once).
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(local_size_x = kLightWorkgroupX, local_size_y = kLightWorkgroupY) in;

layout(set = 0, binding = 0) uniform sampler3D densityPairs;  // linear, transparent-black border
layout(set = 0, binding = 1) writeonly buffer Light { vec2 light[]; };
// The same buffer as RG32F texels: the previous slice is read through it (on
// lavapipe a texel fetch is one gather, a storage-buffer load a loop over the
// SIMD lanes; docs/render_graph.md, "Texel buffers").
layout(set = 0, binding = 2) uniform samplerBuffer lightIn;
layout(set = 0, binding = 3) uniform sampler2D sunlitMap;  // linear, clamp to edge
layout(push_constant) uniform Push { LightSweepPush pc; };

// The axes a, b, c are push constants: a vector indexed by one would live in
// private memory on lavapipe, so components are picked by one-hot masks.
ivec3 oneHot(int axis) { return ivec3(equal(ivec3(axis), ivec3(0, 1, 2))); }
int along(ivec3 v, ivec3 axis) { return v.x * axis.x + v.y * axis.y + v.z * axis.z; }
float along(vec3 v, ivec3 axis) { return dot(v, vec3(axis)); }

ivec3 strides, eA, eB, eC;  // index strides of x, y, z; one-hot a, b, c
int sizeB, sizeC;

// The light arriving from outside the box at point p (light cells).
float sunlitAt(vec3 p) {
  return textureLod(sunlitMap, vec2(dot(pc.sunlitU.xyz, p) + pc.sunlitU.w, dot(pc.sunlitV.xyz, p) + pc.sunlitV.w), 0.0).r;
}

// The two lights at cell (slice, u, v) of axes (a, b, c); what arrives from outside beyond the grid's slice.
vec2 lightAt(int sliceIndex, int u, int v) {
  if (u < 0 || v < 0 || u >= sizeB || v >= sizeC) return vec2(sunlitAt(vec3(sliceIndex * eA + u * eB + v * eC)), 1.0);
  return texelFetch(lightIn, sliceIndex * along(strides, eA) + u * along(strides, eB) + v * along(strides, eC)).xy;
}

void main() {
  ivec3 size = ivec3(pc.size.xyz);
  strides = ivec3(1, size.x, size.x * size.y);
  eA = oneHot(int(pc.axes.x));
  eB = oneHot(int(pc.axes.y));
  eC = oneHot(int(pc.axes.z));
  sizeB = along(size, eB);
  sizeC = along(size, eC);
  ivec2 uv = ivec2(gl_GlobalInvocationID.xy);
  if (uv.x >= sizeB || uv.y >= sizeC) return;
  int s = int(pc.size.w);
  ivec3 q = s * eA + uv.x * eB + uv.y * eC;
  vec3 step = pc.step.xyz;
  int predecessor = s + int(along(step, eA));
  vec3 from = vec3(q) + step;
  vec2 incoming;
  if (predecessor < 0 || predecessor >= along(size, eA)) {
    incoming = vec2(sunlitAt(from), 1.0);
  } else {
    float u = along(from, eB), v = along(from, eC);
    int u0 = int(floor(u)), v0 = int(floor(v));
    float fu = u - float(u0), fv = v - float(v0);
    incoming = mix(mix(lightAt(predecessor, u0, v0), lightAt(predecessor, u0 + 1, v0), fu),
                   mix(lightAt(predecessor, u0, v0 + 1), lightAt(predecessor, u0 + 1, v0 + 1), fu), fv);
  }
  vec3 uvw = densityCoordinates((vec3(q) + 0.5 * step + 0.5) / vec3(size), pc.orientation.x);
  float density = blendDensityPair(textureLod(densityPairs, uvw, 0.0).rg, pc.optics.w);
  float transmittance = exp(-pc.optics.x * density * pc.step.w);
  light[along(q, strides)] = incoming * (transmittance + pc.optics.y * (1.0 - transmittance) * pc.optics.z);
}
