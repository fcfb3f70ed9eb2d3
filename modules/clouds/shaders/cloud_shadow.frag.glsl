#version 460
// One cloud's shadow in the sun-space map (cloud_shadow_body.glsl), from its own light volume.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"

layout(set = 0, binding = 0) uniform sampler3D lightVolume;  // linear, clamp to edge
layout(push_constant) uniform Push { CloudShadowPush shadow; };
#include "cloud_optics.glsl"

vec3 shadowBoxMin() { return shadow.boxMin.xyz; }
vec3 shadowBoxSize() { return shadow.boxSize.xyz; }
float shadowOwnShare(vec3 box) { return texture(lightVolume, box).g; }

#include "cloud_shadow_body.glsl"
