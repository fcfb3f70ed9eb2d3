#version 460
// The march of clouds a few pixels across, many in one draw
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
#include "tiny_cloud_atlas.glsl"

CloudDrawPush cloud;
vec3 slotOrigin, lightCells;  // the slot's first texel; the light's texels in it

void marchBegin() {
  cloud = inCloud;
  slotOrigin = vec3(inSlot.xyz);
  lightCells = vec3(slotLightCells(inSlot.w));
}
vec3 densityAt(vec3 box) { return atlasCoordinates(box, slotOrigin, vec3(kTinySlotCells), vec3(textureSize(atlasDensity, 0))); }
vec3 lightAt(vec3 box) { return atlasCoordinates(box, slotOrigin, lightCells, vec3(textureSize(atlasDensity, 0))); }
bool marchBrickIsEmpty(ivec3 brick, ivec3 bricks) { return false; }
// Zero outside the box, as the march's border reads it.
vec2 marchDensityPair(vec3 box) {
  bool inside = all(greaterThanEqual(box, vec3(0.0))) && all(lessThanEqual(box, vec3(1.0)));
  return inside ? texture(atlasDensity, densityAt(box)).rg : vec2(0.0);
}
vec3 marchLightCells() { return lightCells; }
vec4 marchLightTexel(vec3 box) { return texture(atlasLight, lightAt(box)); }
float marchSunLogLight(vec3 box, vec4 sunStep, uint orientation, float blend) {
  float density = blendDensityPair(marchDensityPair(box + 0.5 * sunStep.xyz), blend);
  return marchLightTexel(box + sunStep.xyz).a - density * sunStep.w * kLog2E;
}
float marchSkyOrders(vec3 box) { return texture(atlasDensity, lightAt(box)).b; }

#include "cloud_march_body.glsl"
