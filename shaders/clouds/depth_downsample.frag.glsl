#version 460
// Half-resolution scene distance for the half-resolution cloud march: the
// nearest of the 2x2 full-resolution pixels (reversed Z -> metres, sky = +inf).
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2D sceneDepth;
layout(location = 0) out float outDistance;

float distanceAt(ivec2 pixel, vec2 fullSize) {
  float depth = texelFetch(sceneDepth, pixel, 0).r;
  if (depth <= 0.0) return 1.0 / 0.0;
  vec2 uv = (vec2(pixel) + 0.5) / fullSize;
  vec4 world = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, depth, 1.0);
  return length(world.xyz / world.w - frame.cameraPosition.xyz);
}

void main() {
  ivec2 full = textureSize(sceneDepth, 0);
  ivec2 base = ivec2(gl_FragCoord.xy) * 2;
  float nearest = 1.0 / 0.0;
  for (int i = 0; i < 4; ++i) nearest = min(nearest, distanceAt(min(base + ivec2(i & 1, i >> 1), full - 1), vec2(full)));
  outDistance = nearest;
}
