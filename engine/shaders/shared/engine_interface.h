// Constants and layouts shared by the engine's C++ and its shaders.
// Only vec4/mat4/uint members, so std140, std430 and C++ agree.
#ifndef VKCLOUDS_SHARED_ENGINE_INTERFACE_H
#define VKCLOUDS_SHARED_ENGINE_INTERFACE_H
#include "shared/interop.h"

SHARED_BEGIN(engine::shared)

// Per-frame values every pass may read (uniform buffer, binding given per pass).
struct FrameUniforms {
  mat4 viewProjection;
  mat4 inverseViewProjection;
  vec4 cameraPosition;   // xyz in metres, w unused
  vec4 cameraForward;    // xyz unit view direction, w: near plane (view depth = near / reversed-Z depth)
  vec4 sunDirection;     // xyz unit vector towards the sun, w = cos(sun angular radius)
  vec4 sunRadiance;      // rgb radiance of the sun disk's light on a surface facing it
  vec4 skyZenith;        // rgb sky radiance straight up
  vec4 skyHorizon;       // rgb sky radiance at the horizon
  vec4 viewport;         // width, height, 1/width, 1/height (of the HDR target)
  vec4 fog;              // x: aerial-perspective density per metre, y: its height falloff per metre
  vec4 time;             // x: seconds, y: frame index
  // The sun's visibility map (what a module such as the clouds casts on the
  // ground): world (x, y, z, 1) to map (u, v); sunShadow.x is 1 when the map
  // is sampled, 0 when every point sees the sun.
  mat4 sunShadowMatrix;
  vec4 sunShadow;
};

// Terrain: per material (whether it is double-sided or textured are specialization constants).
struct TerrainPush {
  vec4 baseColorFactor;
};

// Tonemap.
struct TonemapPush {
  vec4 params;  // x: exposure, y: 1 to encode sRGB in the shader (UNORM targets), z: dither amplitude
};

SHARED_END

#endif
