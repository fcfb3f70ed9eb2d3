#version 460
// The march of clouds a few pixels across, many in one instanced draw
// (tiny_cloud_march.vert.glsl): the march of cloud_march.frag.glsl, reading
// each cloud's coarse copy in its slot of the atlas (tiny_cloud_atlas.h)
// instead of its own images, which one draw could not bind for every cloud.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(set = 0, binding = 0) uniform View { CloudViewUniforms view; };
layout(set = 0, binding = 1) uniform sampler3D atlasDensity;  // pair, sky orders
layout(set = 0, binding = 2) uniform sampler3D atlasLight;
layout(set = 0, binding = 3) uniform sampler2D sceneDepth;
layout(location = 0) flat in CloudDrawPush inCloud;  // from the storage buffer, by the vertex shader
layout(location = 8) flat in uvec4 inSlot;
// As the march's (cloud_march.frag.glsl); every cloud of a draw has the same.
layout(constant_id = 0) const uint kOctaves = 3u;
layout(constant_id = 1) const uint kHalvingOctaves = 0u;
layout(constant_id = 2) const uint kEscapeModel = 0u;
#include "cloud_view.glsl"
#include "cloud_optics.glsl"
#include "cloud_sun_step.glsl"

CloudDrawPush cloud;
vec3 slotOrigin;  // the slot's first texel

void marchBegin() {
  cloud = inCloud;
  slotOrigin = vec3(inSlot.xyz);
}
// Box coordinates to the atlas's, held within the slot's texel centres: a slot's filter never reaches its
// neighbours. Short of the end centres by 1/64 of a texel, where the filter would weigh the next slot's texel by 0
// (and 0 times a NaN of a slot never written is a NaN).
vec3 atlasCoordinates(vec3 box) {
  const float cells = float(kTinySlotCells);
  return (slotOrigin + clamp(box * cells, vec3(0.5 + 1.0 / 64.0), vec3(cells - 0.5 - 1.0 / 64.0))) / vec3(textureSize(atlasDensity, 0));
}
bool marchBrickIsEmpty(ivec3 brick, ivec3 bricks) { return false; }
// Zero outside the box, as the march's border reads it.
vec2 marchDensityPair(vec3 box) {
  bool inside = all(greaterThanEqual(box, vec3(0.0))) && all(lessThanEqual(box, vec3(1.0)));
  return inside ? texture(atlasDensity, atlasCoordinates(box)).rg : vec2(0.0);
}
vec3 marchLightCells() { return vec3(float(kTinySlotCells)); }
vec4 marchLightTexel(vec3 box) { return texture(atlasLight, atlasCoordinates(box)); }
float marchSunLogLight(vec3 box, vec4 sunStep, uint orientation, float blend) {
  float density = blendDensityPair(marchDensityPair(box + 0.5 * sunStep.xyz), blend);
  return marchLightTexel(box + sunStep.xyz).a - density * sunStep.w * kLog2E;
}
float marchSkyOrders(vec3 box) { return texture(atlasDensity, atlasCoordinates(box)).b; }

#include "cloud_march_body.glsl"
