#version 460
// The batched march of tiny clouds (tiny_cloud_march.frag.glsl): vertices
// 6i to 6i + 5 are two triangles over the pixels cloud i covers, the scissor
// the march would set for it. Primitives are drawn in order, so they
// composite far to near as one draw a cloud would.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "tiny_cloud_quad.glsl"

layout(std430, set = 0, binding = 4) readonly buffer Draws { TinyCloudDraw draws[]; };
// The cloud, as flat outputs: the fragments then read no storage buffer, which lavapipe loads lane by lane.
layout(location = 0) flat out CloudDrawPush outCloud;
layout(location = 8) flat out uvec4 outSlot;

void main() {
  uint draw = quadDraw();
  outCloud = draws[draw].cloud;
  outSlot = draws[draw].slot;
  gl_Position = quadCorner(draws[draw].rect);
}
