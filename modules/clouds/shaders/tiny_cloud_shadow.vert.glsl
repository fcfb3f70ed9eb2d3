#version 460
// The shadow map's draw of the casters the tiny clouds' atlas holds
// (tiny_cloud_shadow.frag.glsl): vertices 6i to 6i + 5 are two triangles over
// caster i's footprint, the scissor its own draw would have. The map
// multiplies, so their order does not matter.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "tiny_cloud_quad.glsl"

layout(std430, set = 0, binding = 1) readonly buffer Draws { TinyShadowDraw draws[]; };
// As flat outputs: the fragments then read no storage buffer, which lavapipe loads lane by lane.
layout(location = 0) flat out vec4 outBoxMin;
layout(location = 1) flat out vec4 outBoxSize;
layout(location = 2) flat out uvec4 outSlot;

void main() {
  uint draw = quadDraw();
  outBoxMin = draws[draw].boxMin;
  outBoxSize = draws[draw].boxSize;
  outSlot = draws[draw].slot;
  gl_Position = quadCorner(draws[draw].rect);
}
