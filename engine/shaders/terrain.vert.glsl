#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
// The share of the sun's light that reaches the ground (1 outside the map: clamp to a white border).
layout(set = 0, binding = 2) uniform sampler2D sunVisibility;
#include "sky_model.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;

// Lit vertex colour for the front and the back face: at the terrain's cell
// sizes diffuse light varies too little across a triangle to need
// per-pixel normals, and lavapipe pays for every per-pixel instruction.
layout(location = 0) out vec3 outLitFront;
layout(location = 1) out vec3 outLitBack;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outHaze;  // rgb: haze colour, a: haze amount

// Lambert from the sun (times its visibility) plus a hemispherical ambient from the sky, for unit normal n.
vec3 lighting(vec3 n, float visibility) {
  vec3 sun = frame.sunDirection.xyz;
  float lambert = max(dot(n, sun), 0.0) * smoothstep(-0.05, 0.05, sun.y) * visibility;
  vec3 ambient = mix(frame.skyHorizon.rgb * 0.4, frame.skyZenith.rgb, 0.5 + 0.5 * n.y);
  return frame.sunRadiance.rgb * lambert + ambient;
}

void main() {
  vec3 n = normalize(normal);
  // Per vertex, like the rest of the light: cloud shadows are far wider than the terrain's cells.
  float visibility = 1.0;
  if (frame.sunShadow.x != 0.0) visibility = textureLod(sunVisibility, (frame.sunShadowMatrix * vec4(position, 1.0)).xy, 0.0).r;
  outLitFront = color.rgb * lighting(n, visibility);
  outLitBack = color.rgb * lighting(-n, visibility);
  outUv = uv;
  // Aerial perspective varies slowly across a triangle: evaluated per vertex.
  vec3 toVertex = position - frame.cameraPosition.xyz;
  float haze = hazeAmount(length(toVertex), position.y, frame);
  outHaze = vec4(skyRadiance(normalize(vec3(toVertex.x, max(toVertex.y, 0.0), toVertex.z) + vec3(0.0, 1e-6, 0.0)), frame), haze);
  gl_Position = frame.viewProjection * vec4(position, 1.0);
}
