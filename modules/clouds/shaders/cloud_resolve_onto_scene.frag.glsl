#version 460
// Temporal reprojection's resolve into the history and onto the scene's colour at once (cloud_resolve_body.glsl):
// clouds marched at full resolution need no upsample.
#extension GL_GOOGLE_include_directive : require
#define CLOUD_RESOLVE_ONTO_SCENE
#include "cloud_resolve_body.glsl"
