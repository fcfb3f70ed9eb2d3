#version 460
// The batched march of tiny clouds (tiny_cloud_march.frag.glsl): vertices
// 6i to 6i + 5 are two triangles over the pixels cloud i covers, the scissor
// the march would set for it. Primitives are drawn in order, so they
// composite far to near as one draw a cloud would.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"

layout(std430, set = 0, binding = 4) readonly buffer Draws { TinyCloudDraw draws[]; };
// The cloud, as flat outputs: the fragments then read no storage buffer, which lavapipe loads lane by lane.
layout(location = 0) flat out CloudDrawPush outCloud;
layout(location = 8) flat out uvec4 outSlot;

void main() {
  const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 0), vec2(1, 1), vec2(0, 1));
  uint draw = uint(gl_VertexIndex) / 6u;
  vec4 rect = draws[draw].rect;
  outCloud = draws[draw].cloud;
  outSlot = draws[draw].slot;
  gl_Position = vec4(mix(rect.xy, rect.zw, corners[uint(gl_VertexIndex) % 6u]), 0.0, 1.0);
}
