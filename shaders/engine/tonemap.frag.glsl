#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform sampler2D hdrColor;
layout(push_constant) uniform Push { TonemapPush tonemap; };

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

// Narkowicz's fit of the ACES filmic curve.
vec3 aces(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 encodeSrgb(vec3 linear) {
  return mix(linear * 12.92, 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), linear));
}

void main() {
  vec3 hdr = texture(hdrColor, uv).rgb;
  vec3 mapped = aces(hdr * tonemap.params.x);
  if (tonemap.params.y > 0.5) mapped = encodeSrgb(mapped);
  // Fixed per-pixel dither (interleaved gradient noise) against 8-bit banding in the sky.
  float noise = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  mapped += (noise - 0.5) * tonemap.params.z;
  outColor = vec4(mapped, 1.0);
}
