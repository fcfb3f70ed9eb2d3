#version 460
// The sky's triangle covering the viewport at depth 0 (infinitely far), with
// the view ray per vertex: it is linear across the screen (sky_model.glsl),
// so the fragments get it interpolated instead of two matrix products each.
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
#include "sky_model.glsl"

layout(location = 0) out vec3 outRay;

void main() {
  vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  outRay = viewRayScaled(uv, frame);
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
