#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outColor;

void main() {
  outWorld = position;
  outNormal = normal;
  outUv = uv;
  outColor = color;
  gl_Position = frame.viewProjection * vec4(position, 1.0);
}
