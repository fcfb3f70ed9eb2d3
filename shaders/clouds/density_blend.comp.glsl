#version 460
// The rendered density: the last two smoothed CA states blended linearly by
// the fraction of the step interval elapsed (Dobashi et al. 2000), so a CA
// stepping at 10 Hz renders smoothly at any frame rate.
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kBlendWorkgroupX, local_size_y = kBlendWorkgroupY) in;

layout(set = 0, binding = 0, r32f) readonly uniform image3D previous;
layout(set = 0, binding = 1, r32f) readonly uniform image3D current;
layout(set = 0, binding = 2) writeonly uniform image3D density;  // r16f or r32f
layout(push_constant) uniform Push { BlendPush pc; };

void main() {
  ivec3 size = ivec3(pc.size.xyz);
  ivec3 voxel = ivec3(gl_GlobalInvocationID.xy, 0);
  if (any(greaterThanEqual(voxel.xy, size.xy))) return;
  float a = pc.blend.x;
  for (voxel.z = 0; voxel.z < size.z; ++voxel.z) {
    float p = imageLoad(previous, voxel).r, c = imageLoad(current, voxel).r;
    imageStore(density, voxel, vec4(p * (1.0 - a) + c * a));
  }
}
