#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2D baseColorTexture;
layout(push_constant) uniform Push { TerrainPush draw; };

layout(location = 0) in vec3 normal;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
layout(location = 3) in vec4 haze;
layout(location = 0) out vec4 outColor;

void main() {
  vec4 albedo = draw.baseColorFactor * color;
  if (draw.flags.x != 0u) albedo *= texture(baseColorTexture, uv);
  vec3 n = normalize(gl_FrontFacing ? normal : -normal);
  vec3 sun = frame.sunDirection.xyz;
  // Lambert from the sun plus a hemispherical ambient from the sky.
  float lambert = max(dot(n, sun), 0.0) * smoothstep(-0.05, 0.05, sun.y);
  vec3 ambient = mix(frame.skyHorizon.rgb * 0.4, frame.skyZenith.rgb, 0.5 + 0.5 * n.y);
  vec3 lit = albedo.rgb * (frame.sunRadiance.rgb * lambert + ambient);
  outColor = vec4(mix(lit, haze.rgb, haze.a), 1.0);
}
