#version 460
// Dobashi et al. 2000's continuous density: cld smoothed by a field-function
// kernel (weights and offsets from the host). Terms outside the grid are
// dropped: the air beyond the grid holds no cloud. Mirrors smoothDensity().
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kDensityWorkgroupX, local_size_y = kDensityWorkgroupY) in;

layout(set = 0, binding = 0) readonly buffer State { uint words[]; };
layout(set = 0, binding = 1) readonly buffer Kernel { vec4 taps[]; };  // xyz: offset, w: weight
layout(set = 0, binding = 2) writeonly uniform image3D smoothed;
layout(push_constant) uniform Push { DensityPush pc; };

void main() {
  ivec3 size = ivec3(pc.size.xyz);
  ivec3 voxel = ivec3(gl_GlobalInvocationID.xy, 0);
  if (any(greaterThanEqual(voxel.xy, size.xy))) return;
  uint cldPlane = kPlaneCld * pc.kernel.y;
  for (voxel.z = 0; voxel.z < size.z; ++voxel.z) {
    float sum = 0.0;
    for (uint t = 0u; t < pc.kernel.x; ++t) {
      ivec3 p = voxel + ivec3(taps[t].xyz);
      if (any(lessThan(p, ivec3(0))) || any(greaterThanEqual(p, size))) continue;
      uint word = words[cldPlane + (uint(p.z) * uint(size.y) + uint(p.y)) * pc.size.w + uint(p.x) / 32u];
      sum += taps[t].w * float((word >> (uint(p.x) & 31u)) & 1u);
    }
    imageStore(smoothed, voxel, vec4(sum * pc.scale.x));
  }
}
