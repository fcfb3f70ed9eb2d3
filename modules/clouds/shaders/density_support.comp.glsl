#version 460
// Where the smoothed density can be non-zero, per brick, from the cld bits
// (see SupportPush in shared/clouds_interface.h): a brick is flagged when a
// cld bit lies within the margin (kernel radius + 1 voxel) of it.
// pairSupport covers both halves of the density pair, stateSupport remembers
// the newest state's.
//
// One invocation per row of bricks along x: it ORs the cld words of every
// voxel row in the bricks' (y, z) window (the brick edge and the margin on
// either side), then tests each brick's x range, margin included, in the ORed
// words. Each word is fetched once per row of bricks; with an invocation per
// brick it was fetched for every brick whose range touched it, in loops that
// ran as long as the slowest of eight lanes (256^3: 4-7 ms in a frame).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "shared/clouds_interface.h"

layout(local_size_x = kSupportWorkgroupSize) in;
layout(set = 0, binding = 0) uniform usamplerBuffer words;  // the state as uint texels
layout(set = 0, binding = 1) buffer StateSupport { uint stateSupport[]; };
layout(set = 0, binding = 2) writeonly buffer PairSupport { uint pairSupport[]; };
layout(push_constant) uniform Push { SupportPush pc; };

// The grid's shape along x and the margin, fixed for a cloud's life: the
// word and brick loops unroll. A row's words are ORed a chunk at a time.
layout(constant_id = 0) const uint kChunkWords = 1u;  // min(caWordsPerRow(X), 8)
layout(constant_id = 1) const uint kBricksX = 1u;     // at most 16 (SupportGrid::of)
layout(constant_id = 2) const uint kEdge = 4u;        // brick edge in voxels
layout(constant_id = 3) const int kMargin = 2;        // kernel radius + 1

// The bits [first, last) of a word; none when last <= first.
uint bitRange(int first, int last) {
  uint below = last >= 32 ? 0xffffffffu : (1u << uint(max(last, 0))) - 1u;
  uint under = first >= 32 ? 0xffffffffu : (1u << uint(max(first, 0))) - 1u;
  return last > first ? below & ~under : 0u;
}

void main() {
  uint id = gl_GlobalInvocationID.x;
  uvec2 count = pc.rows.zw;
  if (id >= count.x * count.y) return;
  ivec2 b = ivec2(pc.rows.xy + uvec2(id % count.x, id / count.x));  // the brick row's y and z
  ivec2 size = ivec2(pc.size.yz);
  int edge = int(kEdge);
  ivec2 lo = max(b * edge - kMargin, ivec2(0)), hi = min((b + 1) * edge + kMargin, size);
  uint cldPlane = kPlaneCld * pc.planes.x, realWords = caWordsPerRow(pc.size.x);

  uint found = 0u;  // bit bx: brick bx of the row
  for (uint chunk = 0u; chunk * kChunkWords < realWords; ++chunk) {
    uint ored[kChunkWords];
    [[unroll]] for (uint w = 0u; w < kChunkWords; ++w) ored[w] = 0u;
    for (int z = lo.y; z < hi.y; ++z)
      for (int y = lo.x; y < hi.x; ++y) {
        uint row = uint(z * size.x + y);
        [[unroll]] for (uint w = 0u; w < kChunkWords; ++w) {
          uint word = min(chunk * kChunkWords + w, realWords - 1u);  // BitLayout::wordIndex
          uint bits = texelFetch(words, int(cldPlane + ((word / 4u) * pc.planes.y + row) * 4u + word % 4u)).x;
          ored[w] |= chunk * kChunkWords + w < realWords ? bits : 0u;
        }
      }
    // Each brick's x range, margin included, in the chunk's words (bits
    // beyond the grid's X are 0 in the state, so it needs no clamp there).
    int chunkX = int(32u * kChunkWords * chunk);
    [[unroll]] for (uint bx = 0u; bx < kBricksX; ++bx) {
      int first = int(bx * kEdge) - kMargin - chunkX, last = int((bx + 1u) * kEdge) + kMargin - chunkX;
      uint hit = 0u;
      [[unroll]] for (uint w = 0u; w < kChunkWords; ++w) hit |= ored[w] & bitRange(first - int(32u * w), last - int(32u * w));
      found |= hit != 0u ? 1u << bx : 0u;
    }
  }

  uint rowStart = (uint(b.y) * pc.size.w + uint(b.x)) * kBricksX;
  bool reset = pc.planes.z != 0u;
  [[unroll]] for (uint bx = 0u; bx < kBricksX; ++bx) {
    uint brick = rowStart + bx, current = (found >> bx) & 1u;
    pairSupport[brick] = reset ? current : (current | stateSupport[brick]);
    stateSupport[brick] = current;
  }
}
