#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/engine_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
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
// The sun's part of the light for each face, and where the vertex lies in the
// sun-visibility map: the fragment shader takes out what the map shadows.
// (Sampling the map here, per vertex, made lavapipe leak host memory every frame.)
layout(location = 4) out vec3 outSunFront;
layout(location = 5) out vec3 outSunBack;
layout(location = 6) out vec2 outShadowUv;

// Lambert from the sun, for unit normal n.
vec3 sunLight(vec3 n) {
  vec3 sun = frame.sunDirection.xyz;
  return frame.sunRadiance.rgb * max(dot(n, sun), 0.0) * smoothstep(-0.05, 0.05, sun.y);
}

// A hemispherical ambient from the sky.
vec3 skyLight(vec3 n) { return mix(frame.skyHorizon.rgb * 0.4, frame.skyZenith.rgb, 0.5 + 0.5 * n.y); }

void main() {
  vec3 n = normalize(normal);
  outSunFront = color.rgb * sunLight(n);
  outSunBack = color.rgb * sunLight(-n);
  outLitFront = outSunFront + color.rgb * skyLight(n);
  outLitBack = outSunBack + color.rgb * skyLight(-n);
  outShadowUv = (frame.sunShadowMatrix * vec4(position, 1.0)).xy;
  outUv = uv;
  // Aerial perspective varies slowly across a triangle: evaluated per vertex.
  vec3 toVertex = position - frame.cameraPosition.xyz;
  float haze = hazeAmount(length(toVertex), position.y, frame);
  outHaze = vec4(skyRadiance(normalize(vec3(toVertex.x, max(toVertex.y, 0.0), toVertex.z) + vec3(0.0, 1e-6, 0.0)), frame), haze);
  gl_Position = frame.viewProjection * vec4(position, 1.0);
}
