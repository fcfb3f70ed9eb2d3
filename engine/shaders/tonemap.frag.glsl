#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform sampler2D hdrColor;
layout(push_constant) uniform Push { TonemapPush tonemap; };

layout(location = 0) out vec4 outColor;

// Narkowicz's fit of the ACES filmic curve.
vec3 aces(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The sRGB curve. Above the linear toe, 1.055 x^(1/2.4) - 0.055 is replaced by
// a least-squares fit in x^(1/2), x^(1/4), x^(1/8) and x (within 0.012 of an
// 8-bit step on [0.0031308, 1]): three square roots cost lavapipe far less
// than pow's log2 and exp2.
vec3 encodeSrgb(vec3 linear) {
  vec3 s2 = sqrt(linear), s4 = sqrt(s2), s8 = sqrt(s4);
  vec3 curve = 0.642368 * s2 + 0.712108 * s4 - 0.336869 * s8 - 0.017564 * linear;
  return mix(linear * 12.92, curve, step(vec3(0.0031308), linear));
}

void main() {
  vec3 hdr = texelFetch(hdrColor, ivec2(gl_FragCoord.xy), 0).rgb;  // same extent as the output
  vec3 mapped = aces(hdr * tonemap.params.x);
  if (tonemap.params.y > 0.5) mapped = encodeSrgb(mapped);
  // Fixed per-pixel dither (interleaved gradient noise) against 8-bit banding in the sky.
  float noise = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  mapped += (noise - 0.5) * tonemap.params.z;
  outColor = vec4(mapped, 1.0);
}
