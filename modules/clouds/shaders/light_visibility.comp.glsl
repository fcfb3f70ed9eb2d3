#version 460
// The light volume's third channel (light_visibility.h; visibilityVolumeCpu
// is the reference): the mean over the six axis directions of a light cell's
// transmittance to the box's faces. One dispatch per axis, x, y then z; an
// invocation walks one column of cells along it twice, first for the
// column's whole optical depth, then for each cell's depth towards the low
// face (the cells before it and half its own); the depth towards the high
// face is the rest. The density is sampled once a cell, by the x pass, and
// kept in the third channel while the sum of transmittances grows in the
// fourth (a trilinear sample of the density pair is most of the pass's cost
// on lavapipe: six a cell took three times as long); the z pass leaves the
// visibility in the third and log2 of the light in the fourth (lightTexel).
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(local_size_x = kVisibilityWorkgroup, local_size_y = kVisibilityWorkgroup) in;
layout(set = 0, binding = 0) uniform sampler3D densityPairs;  // linear, transparent-black border
layout(set = 0, binding = 1, rgba32f) uniform image3D lightImage;  // x, y: the light sweep's
layout(push_constant) uniform Push { LightVisibilityPush pc; };
// 0: the x pass (samples the density), 1: the y pass, 2: the z pass (leaves the visibility). A specialization
// constant: lavapipe runs both sides of a branch, so a uniform one would sample the density in every pass.
layout(constant_id = 0) const uint kPass = 0u;

ivec3 size;

int along(ivec3 v, ivec3 axis) { return v.x * axis.x + v.y * axis.y + v.z * axis.z; }

float sampledDensity(ivec3 cell) {
  vec3 uvw = densityCoordinates((vec3(cell) + 0.5) / vec3(size), pc.pass.y);
  return blendDensityPair(textureLod(densityPairs, uvw, 0.0).rg, pc.optics.y);
}

void main() {
  size = ivec3(pc.size.xyz);
  // One-hot axes: a vector indexed by a push constant would live in private memory on lavapipe.
  int axis = int(pc.size.w);
  ivec3 eA = ivec3(equal(ivec3(axis), ivec3(0, 1, 2)));
  ivec3 eB = ivec3(equal(ivec3((axis + 1) % 3), ivec3(0, 1, 2)));
  ivec3 eC = ivec3(equal(ivec3((axis + 2) % 3), ivec3(0, 1, 2)));
  ivec2 uv = ivec2(gl_GlobalInvocationID.xy);
  if (uv.x >= along(size, eB) || uv.y >= along(size, eC)) return;
  ivec3 base = uv.x * eB + uv.y * eC;
  int cells = along(size, eA);
  const bool first = kPass == 0u, last = kPass == 2u;
  float total = 0.0;
  for (int j = 0; j < cells; ++j) {
    ivec3 cell = base + j * eA;
    vec4 texel = imageLoad(lightImage, cell);
    float density = first ? sampledDensity(cell) : texel.z;
    if (first) imageStore(lightImage, cell, vec4(texel.xy, density, 0.0));  // read back below, by this invocation
    total += density;
  }
  float before = 0.0;  // density summed over the cells below j
  for (int j = 0; j < cells; ++j) {
    ivec3 cell = base + j * eA;
    vec4 texel = imageLoad(lightImage, cell);
    float low = before + 0.5 * texel.z, high = max(total - low, 0.0);
    before += texel.z;
    float sum = exp(-pc.optics.x * low) + exp(-pc.optics.x * high) + texel.w;
    imageStore(lightImage, cell, last ? vec4(texel.xy, sum / 6.0, log2(max(texel.x, kMinLight))) : vec4(texel.xyz, sum));
  }
}
