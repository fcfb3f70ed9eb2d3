#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
#include "engine/sky_model.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec2 outUv;
layout(location = 2) out vec4 outColor;
layout(location = 3) out vec4 outHaze;  // rgb: haze colour, a: haze amount

void main() {
  outNormal = normal;
  outUv = uv;
  outColor = color;
  // Aerial perspective varies slowly across a triangle: evaluated per vertex.
  vec3 toVertex = position - frame.cameraPosition.xyz;
  float haze = hazeAmount(length(toVertex), position.y, frame);
  outHaze = vec4(skyRadiance(normalize(vec3(toVertex.x, max(toVertex.y, 0.0), toVertex.z) + vec3(0.0, 1e-6, 0.0)), frame), haze);
  gl_Position = frame.viewProjection * vec4(position, 1.0);
}
