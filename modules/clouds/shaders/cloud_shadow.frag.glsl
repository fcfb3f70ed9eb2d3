#version 460
// One cloud's shadow in the sun-space map: the texel's ray towards the sun
// meets the box; the light the light volume holds where the ray leaves the box
// on the ground side is the share of the sun's light the cloud passes (its
// forward scattering included, as the march lights the cloud itself; its own
// share, without the shadow of other clouds). Drawn with dst *= alpha, so the
// map holds the product over the clouds, each counted once.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"

layout(set = 0, binding = 0) uniform sampler3D lightVolume;  // linear, clamp to edge
layout(push_constant) uniform Push { CloudShadowPush shadow; };
#include "cloud_optics.glsl"

layout(location = 0) out vec4 outColor;

void main() {
  vec2 uv = gl_FragCoord.xy / vec2(shadow.size.xy);
  vec3 point = shadow.origin.xyz + (uv.x - 0.5) * shadow.axisU.xyz + (uv.y - 0.5) * shadow.axisV.xyz;
  vec3 sun = shadow.sun.xyz;
  vec2 hit = intersectBox(point, sun, shadow.boxMin.xyz, shadow.boxMin.xyz + shadow.boxSize.xyz);
  float visibility = 1.0;
  // The smaller parameter is where the ray, coming from the sun, leaves the box.
  // The cloud's own share (.g): the product over the clouds then counts each once.
  if (hit.y > hit.x) visibility = texture(lightVolume, (point + hit.x * sun - shadow.boxMin.xyz) / shadow.boxSize.xyz).g;
  outColor = vec4(0.0, 0.0, 0.0, visibility);
}
