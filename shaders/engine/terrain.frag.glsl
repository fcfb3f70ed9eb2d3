#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2D baseColorTexture;
layout(push_constant) uniform Push { TerrainPush draw; };
#include "engine/sky_model.glsl"

layout(location = 0) in vec3 world;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;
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

  // Aerial perspective: distant terrain fades into the horizon sky.
  vec3 toFragment = world - frame.cameraPosition.xyz;
  float dist = length(toFragment);
  float heightFactor = exp(-max(world.y, 0.0) * frame.fog.y);
  float haze = 1.0 - exp(-dist * frame.fog.x * heightFactor);
  vec3 hazeColor = skyRadiance(normalize(vec3(toFragment.x, max(toFragment.y, 0.0), toFragment.z)), frame);
  outColor = vec4(mix(lit, hazeColor, haze), 1.0);
}
