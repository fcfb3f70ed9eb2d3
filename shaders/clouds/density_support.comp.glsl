#version 460
// Where the smoothed density can be non-zero, per brick, from the cld bits
// (see SupportPush in shared/clouds_interface.h): pairSupport covers both
// halves of the density pair, stateSupport remembers the newest state's.
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kSupportWorkgroupSize) in;
layout(set = 0, binding = 0) uniform usamplerBuffer words;  // the state as uint texels
layout(set = 0, binding = 1) buffer StateSupport { uint stateSupport[]; };
layout(set = 0, binding = 2) writeonly buffer PairSupport { uint pairSupport[]; };
layout(push_constant) uniform Push { SupportPush pc; };

void main() {
  // One invocation per brick of the region, x fastest.
  uint id = gl_GlobalInvocationID.x;
  uvec3 bricks = pc.bricks.xyz, count = pc.regionCount.xyz;
  if (id >= count.x * count.y * count.z) return;
  ivec3 b = ivec3(pc.regionFirst.xyz + uvec3(id % count.x, (id / count.x) % count.y, id / (count.x * count.y)));
  uint brick = (uint(b.z) * bricks.y + uint(b.y)) * bricks.x + uint(b.x);
  int edge = int(pc.bricks.w), margin = int(pc.size.w);
  ivec3 size = ivec3(pc.size.xyz);
  ivec3 lo = max(b * edge - margin, ivec3(0)), hi = min((b + 1) * edge + margin, size);
  uint cldPlane = kPlaneCld * pc.planes.x;
  bool found = false;
  for (int z = lo.z; z < hi.z && !found; ++z)
    for (int y = lo.y; y < hi.y && !found; ++y) {
      uint row = uint(z * size.y + y);
      for (int w = lo.x / 32; w <= (hi.x - 1) / 32; ++w) {
        // Bits lo.x .. hi.x-1 of the row that fall in word w (BitLayout::wordIndex).
        int first = max(lo.x - w * 32, 0), last = min(hi.x - w * 32, 32);
        uint mask = (last - first == 32) ? 0xffffffffu : ((1u << uint(last - first)) - 1u) << uint(first);
        uint word = texelFetch(words, int(cldPlane + ((uint(w) / 4u) * pc.planes.y + row) * 4u + uint(w) % 4u)).x;
        found = found || (word & mask) != 0u;
      }
    }
  uint current = found ? 1u : 0u;
  pairSupport[brick] = pc.planes.z != 0u ? current : (current | stateSupport[brick]);
  stateSupport[brick] = current;
}
