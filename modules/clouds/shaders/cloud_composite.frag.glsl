#version 460
// The edge-aware upsample of half-resolution clouds (cloud_composite_body.glsl).
#extension GL_GOOGLE_include_directive : require
#include "cloud_composite_body.glsl"
