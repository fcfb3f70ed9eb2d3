#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1) uniform sampler2D baseColorTexture;
// The share of the sun's light that reaches the ground (1 outside the map: a white border).
layout(set = 0, binding = 2) uniform sampler2D sunVisibility;
layout(push_constant) uniform Push { TerrainPush draw; };
// Per material, so a shader without a texture or back faces neither samples
// nor interpolates what it does not use (on lavapipe, a quarter of the pass).
layout(constant_id = 0) const bool kDoubleSided = false;
layout(constant_id = 1) const bool kTextured = false;

layout(location = 0) in vec3 litFront;  // vertex colour times the light (terrain.vert.glsl)
layout(location = 1) in vec3 litBack;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 haze;
layout(location = 4) in vec3 sunFront;  // the sun's part of litFront
layout(location = 5) in vec3 sunBack;
layout(location = 6) in vec2 shadowUv;  // in the sun-visibility map
layout(location = 0) out vec4 outColor;

void main() {
  vec3 albedo = draw.baseColorFactor.rgb;
  if (kTextured) albedo *= texture(baseColorTexture, uv).rgb;
  bool back = kDoubleSided && !gl_FrontFacing;  // single-sided: back faces are culled
  vec3 lit = back ? litBack : litFront;
  if (frame.sunShadow.x != 0.0) lit -= (back ? sunBack : sunFront) * (1.0 - texture(sunVisibility, shadowUv).r);
  outColor = vec4(mix(lit * albedo, haze.rgb, haze.a), 1.0);
}
