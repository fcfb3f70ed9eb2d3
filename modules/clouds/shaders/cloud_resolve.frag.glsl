#version 460
// Temporal reprojection's resolve into the history (cloud_resolve_body.glsl).
#extension GL_GOOGLE_include_directive : require
#include "cloud_resolve_body.glsl"
