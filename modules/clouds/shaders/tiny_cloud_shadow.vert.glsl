#version 460
// The shadow map's draw of the casters the tiny clouds' atlas holds
// (tiny_cloud_shadow.frag.glsl): vertices 6i to 6i + 5 are two triangles over
// caster i's footprint, the scissor its own draw would have. The map
// multiplies, so their order does not matter.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"

layout(std430, set = 0, binding = 1) readonly buffer Draws { TinyShadowDraw draws[]; };
// As flat outputs: the fragments then read no storage buffer, which lavapipe loads lane by lane.
layout(location = 0) flat out vec4 outBoxMin;
layout(location = 1) flat out vec4 outBoxSize;
layout(location = 2) flat out uvec4 outSlot;

void main() {
  const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 0), vec2(1, 1), vec2(0, 1));
  uint draw = uint(gl_VertexIndex) / 6u;
  vec4 rect = draws[draw].rect;
  outBoxMin = draws[draw].boxMin;
  outBoxSize = draws[draw].boxSize;
  outSlot = draws[draw].slot;
  gl_Position = vec4(mix(rect.xy, rect.zw, corners[uint(gl_VertexIndex) % 6u]), 0.0, 1.0);
}
