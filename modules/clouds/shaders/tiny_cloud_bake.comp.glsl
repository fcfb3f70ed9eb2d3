#version 460
// Copies one cloud into its slot of the tiny clouds' atlas (tiny_cloud_atlas.h):
// its density pairs at kTinySlotCells a side in the box's own axes (the
// density's orientation undone), its light volume and sky orders at their own
// texels where they fit (taken at their centres: exact) and at the slot's
// where they do not. A density finer than the slot is the mean of eight
// trilinear taps a quarter of a texel off the texel's centre along every axis
// (the exact box filter of a grid twice as fine, smoother than one tap for
// finer ones); the rest, coarser or as fine, one tap at the centre (eight cost
// a bake 8x). One invocation a texel, a workgroup a layer of the slot.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;  // kTinySlotCells x kTinySlotCells

layout(set = 0, binding = 0) uniform sampler3D densityPairs;  // zero outside the box, as the march reads it
layout(set = 0, binding = 1) uniform sampler3D lightVolume;
layout(set = 0, binding = 2) uniform sampler3D skyOrders;     // the light volume again outside the orders model
layout(set = 0, binding = 3, rgba16f) uniform writeonly image3D atlasDensity;  // pair, sky orders, 0
layout(set = 0, binding = 4, rgba16f) uniform writeonly image3D atlasLight;    // the light volume's four channels
layout(push_constant) uniform Push { TinyBakePush bake; };

void main() {
  const float slotCells = float(kTinySlotCells);
  ivec3 texel = ivec3(gl_GlobalInvocationID);
  vec3 box = (vec3(texel) + 0.5) / slotCells;
  vec2 pair = vec2(0.0);
  int taps = bake.taps.x == 2u ? 8 : 1;
  for (int tap = 0; tap < taps; ++tap) {
    vec3 offset = taps == 1 ? vec3(0.0) : (vec3(tap & 1, (tap >> 1) & 1, tap >> 2) - 0.5) * (0.5 / slotCells);
    pair += texture(densityPairs, densityCoordinates(box + offset, bake.slot.w)).rg;
  }
  // Texels past the light's (where it fits in fewer) are written too, and never read.
  vec3 lightBox = (vec3(texel) + 0.5) / vec3(slotLightCells(bake.taps.y));
  ivec3 target = ivec3(bake.slot.xyz) + texel;
  imageStore(atlasDensity, target, vec4(pair / float(taps), texture(skyOrders, lightBox).r, 0.0));
  imageStore(atlasLight, target, texture(lightVolume, lightBox));
}
