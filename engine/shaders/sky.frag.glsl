#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
#include "sky_model.glsl"

layout(location = 0) in vec3 ray;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 dir = normalize(ray);
  outColor = vec4(skyRadiance(dir, frame) + sunDisk(dir, frame), 1.0);
}
