#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
#include "engine/sky_model.glsl"

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
  // Reversed Z: depth 0 is infinitely far away.
  vec4 far = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, 0.0, 1.0);
  vec4 near = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
  vec3 dir = normalize(far.xyz * near.w - near.xyz * far.w);
  outColor = vec4(skyRadiance(dir, frame) + sunDisk(dir, frame), 1.0);
}
