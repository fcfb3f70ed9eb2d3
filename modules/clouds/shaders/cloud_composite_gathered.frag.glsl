#version 460
// The edge-aware upsample of the resolved half-resolution clouds, their scene distances gathered from the
// resolve's low-resolution image (cloud_composite_body.glsl).
#extension GL_GOOGLE_include_directive : require
#define CLOUD_COMPOSITE_GATHERED
#include "cloud_composite_body.glsl"
