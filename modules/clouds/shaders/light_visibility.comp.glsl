#version 460
// The light volume's third channel (light_visibility.h; visibilityVolumeCpu
// is the reference): the mean over the six axis directions of a light cell's
// transmittance to the box's faces. One dispatch per axis; an invocation
// walks one column of cells along it twice, first for the column's whole
// optical depth, then for each cell's depth towards the low face (the cells
// before it and half its own); the depth towards the high face is the rest.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(local_size_x = kVisibilityWorkgroup, local_size_y = kVisibilityWorkgroup) in;
layout(set = 0, binding = 0) uniform sampler3D densityPairs;  // linear, transparent-black border
layout(set = 0, binding = 1, rgba32f) uniform image3D lightImage;  // x, y, w: the light sweep's, z: written here
layout(push_constant) uniform Push { LightVisibilityPush pc; };

ivec3 size;

int along(ivec3 v, ivec3 axis) { return v.x * axis.x + v.y * axis.y + v.z * axis.z; }

float densityAt(ivec3 cell) {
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
  float total = 0.0;
  for (int j = 0; j < cells; ++j) total += densityAt(base + j * eA);
  float before = 0.0;  // density summed over the cells below j
  for (int j = 0; j < cells; ++j) {
    ivec3 cell = base + j * eA;
    float density = densityAt(cell);
    float low = before + 0.5 * density, high = max(total - low, 0.0);
    before += density;
    vec4 texel = imageLoad(lightImage, cell);
    float sum = exp(-pc.optics.x * low) + exp(-pc.optics.x * high) + (pc.pass.x == 0u ? 0.0 : texel.z);
    imageStore(lightImage, cell, vec4(texel.xy, pc.pass.x == 2u ? sum / 6.0 : sum, texel.w));
  }
}
