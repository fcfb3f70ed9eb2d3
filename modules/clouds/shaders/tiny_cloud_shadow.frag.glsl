#version 460
// The shadows of casters the tiny clouds' atlas holds, many in one draw
// (tiny_cloud_shadow.vert.glsl): cloud_shadow_body.glsl reading each cloud's
// coarse copy of its light.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"

layout(set = 0, binding = 0) uniform sampler3D atlasLight;
layout(push_constant) uniform Push { CloudShadowPush shadow; };  // the map's frame; its box is unused
layout(location = 0) flat in vec4 inBoxMin;
layout(location = 1) flat in vec4 inBoxSize;
layout(location = 2) flat in uvec4 inSlot;
#include "cloud_optics.glsl"
#include "tiny_cloud_atlas.glsl"

vec3 shadowBoxMin() { return inBoxMin.xyz; }
vec3 shadowBoxSize() { return inBoxSize.xyz; }
float shadowOwnShare(vec3 box) {
  return texture(atlasLight, atlasCoordinates(box, vec3(inSlot.xyz), vec3(slotLightCells(inSlot.w)), vec3(textureSize(atlasLight, 0)))).g;
}

#include "cloud_shadow_body.glsl"
