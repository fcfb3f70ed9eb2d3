#version 460
// Copies one cloud into its slot of the tiny clouds' atlas (tiny_cloud_atlas.h):
// its density pairs at kTinySlotCells a side in the box's own axes (the
// density's orientation undone), its light volume and sky orders at their own
// texels where they fit (taken at their centres: exact) and at the slot's
// where they do not. A density finer than the slot is the mean of eight
// trilinear taps a quarter of a texel off the texel's centre along every axis
// (the exact box filter of a grid twice as fine, smoother than one tap for
// finer ones); the rest, coarser or as fine, one tap at the centre (eight cost
// a bake 8x). One invocation a texel, a workgroup a layer of a slot: workgroup
// z is layer z % 8 of cloud z / 8, up to kTinyBakesPerDispatch clouds a
// dispatch, each read through bindings of its own (no descriptor indexing: an
// if per cloud, uniform in the workgroup).
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;  // kTinySlotCells x kTinySlotCells

// Zero outside the box, as the march reads them.
layout(set = 0, binding = 0) uniform sampler3D pairs0;
layout(set = 0, binding = 1) uniform sampler3D pairs1;
layout(set = 0, binding = 2) uniform sampler3D pairs2;
layout(set = 0, binding = 3) uniform sampler3D pairs3;
layout(set = 0, binding = 4) uniform sampler3D light0;
layout(set = 0, binding = 5) uniform sampler3D light1;
layout(set = 0, binding = 6) uniform sampler3D light2;
layout(set = 0, binding = 7) uniform sampler3D light3;
// The light volume again outside the orders model.
layout(set = 0, binding = 8) uniform sampler3D sky0;
layout(set = 0, binding = 9) uniform sampler3D sky1;
layout(set = 0, binding = 10) uniform sampler3D sky2;
layout(set = 0, binding = 11) uniform sampler3D sky3;
layout(set = 0, binding = 12, rgba16f) uniform writeonly image3D atlasDensity;  // pair, sky orders, 0
layout(set = 0, binding = 13, rgba16f) uniform writeonly image3D atlasLight;    // the light volume's four channels
layout(push_constant) uniform Push { TinyBakePush bake; };

vec2 pairOf(uint cloud, vec3 uvw) {
  if (cloud == 0u) return texture(pairs0, uvw).rg;
  if (cloud == 1u) return texture(pairs1, uvw).rg;
  if (cloud == 2u) return texture(pairs2, uvw).rg;
  return texture(pairs3, uvw).rg;
}
vec4 lightOf(uint cloud, vec3 box) {
  if (cloud == 0u) return texture(light0, box);
  if (cloud == 1u) return texture(light1, box);
  if (cloud == 2u) return texture(light2, box);
  return texture(light3, box);
}
float skyOf(uint cloud, vec3 box) {
  if (cloud == 0u) return texture(sky0, box).r;
  if (cloud == 1u) return texture(sky1, box).r;
  if (cloud == 2u) return texture(sky2, box).r;
  return texture(sky3, box).r;
}

void main() {
  const float slotCells = float(kTinySlotCells);
  uint cloud = gl_WorkGroupID.z / kTinySlotCells;
  ivec3 texel = ivec3(gl_LocalInvocationID.xy, gl_WorkGroupID.z % kTinySlotCells);
  vec3 box = (vec3(texel) + 0.5) / slotCells;
  uvec4 slot = bake.slot[cloud], tapping = bake.taps[cloud];
  vec2 pair = vec2(0.0);
  int taps = tapping.x == 2u ? 8 : 1;
  for (int tap = 0; tap < taps; ++tap) {
    vec3 offset = taps == 1 ? vec3(0.0) : (vec3(tap & 1, (tap >> 1) & 1, tap >> 2) - 0.5) * (0.5 / slotCells);
    pair += pairOf(cloud, densityCoordinates(box + offset, slot.w));
  }
  // Texels past the light's (where it fits in fewer) are written too, and never read.
  vec3 lightBox = (vec3(texel) + 0.5) / vec3(slotLightCells(tapping.y));
  ivec3 target = ivec3(slot.xyz) + texel;
  imageStore(atlasDensity, target, vec4(pair / float(taps), skyOf(cloud, lightBox), 0.0));
  imageStore(atlasLight, target, lightOf(cloud, lightBox));
}
