#version 460
// Dobashi et al. 2000's continuous density: cld smoothed by a field-function
// kernel (weights from the host), 32 voxels (one state word) per
// invocation. Terms outside the grid are dropped: the air beyond the grid
// holds no cloud. Mirrors smoothDensity(). The result becomes the `current`
// half of each voxel's density pair; the old current becomes `previous`.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "shared/clouds_interface.h"

layout(local_size_x = kDensityWorkgroupSize) in;

// The kernel radius and the pair format are specialization constants, so the
// taps unroll and only one format's stores are compiled. At 256^3 unrolling
// took the smoothing to 0.68 of its time with the taps in a buffer, and one
// format to 0.45: lavapipe runs both sides of a branch on a uniform value,
// masking the inactive one, so the float stores had run beside the half ones.
layout(constant_id = 0) const int kRadius = 1;
layout(constant_id = 1) const uint kPairFormat = kPairHalf;
const int kMaxD2 = kRadius * kRadius;  // the squared distances of the taps: 0 .. kMaxD2

// The state and the weights through texel views (lavapipe: gathers, not
// per-lane loops): the state as uint words, the weights as one float per
// squared distance (densityWeightsData).
layout(set = 0, binding = 0) uniform usamplerBuffer words;
layout(set = 0, binding = 1) uniform samplerBuffer weights;
// The pairs are read (their old current becomes previous) through a uvec4
// texel view of the buffer they are written to: each invocation fetches its
// own texels before it stores them. Storage-buffer loads of them took a third
// of the smoothing's time at 256^3.
layout(set = 0, binding = 2) writeonly buffer HalfPairs { uvec4 halfPairs[]; };   // kPairHalf: half bits, previous low, current high (packHalf2x16's layout), 4 voxels
layout(set = 0, binding = 3) writeonly buffer FloatPairs { vec4 floatPairs[]; };  // kPairFloat: 2 voxels
layout(set = 0, binding = 4) uniform usamplerBuffer oldPairs;                     // the same buffer, uvec4 texels
// Where the old pairs can be non-zero: the pair support of the last step (a
// brick flag per uint), written after the last smoothing. A word whose bricks
// are all clear holds (0, 0): it reads nothing, and writes only if its new
// density is not all 0. Much of a cloud's content box is such words.
layout(set = 0, binding = 5) uniform usamplerBuffer oldSupport;
layout(push_constant) uniform Push { DensityPush pc; };

uint rowsPerPlane;
// Bits of a class's tap count: the largest class has 1, 6, 12, 30, 48 taps at radius 0 .. 4.
const uint kCounterBits = kRadius == 0 ? 1u : kRadius == 1 ? 3u : uint(kRadius) + 2u;

// Word `w` of row (y, z) of the cld plane (BitLayout::wordIndex); 0 outside the row.
uint cldWord(int w, int y, int z) {
  if (w < 0 || uint(w) * 32u >= pc.size.x) return 0u;
  uint row = uint(z) * pc.size.y + uint(y);
  return texelFetch(words, int(kPlaneCld * pc.planes.x + ((uint(w) / 4u) * rowsPerPlane + row) * 4u + uint(w) % 4u)).x;
}

void main() {
  ivec3 size = ivec3(pc.size.xyz);
  uint realWords = caWordsPerRow(pc.size.x);
  rowsPerPlane = pc.planes.y;
  // One invocation per word of the region (words, layers, slices; the
  // pairs outside it keep what they hold), words fastest.
  uint id = gl_GlobalInvocationID.x;
  uvec3 count = pc.regionCount.xyz;
  if (id >= count.x * count.y * count.z) return;
  int w = int(pc.regionFirst.x + id % count.x);
  id /= count.x;
  int y = int(pc.regionFirst.y + id % count.y), z = int(pc.regionFirst.z + id / count.y);
  uint row = uint(z * size.y + y);

  bool reset = pc.planes.z != 0u;
  bool oldEmpty = !reset;
  if (!reset) {
    uint edge = pc.support.z;
    uint brickRow = (uint(z) / edge * pc.support.y + uint(y) / edge) * pc.support.x;
    uint lastX = min(uint(w) * 32u + 31u, pc.size.x - 1u);
    for (uint bx = uint(w) * 32u / edge; bx <= lastX / edge; ++bx) oldEmpty = oldEmpty && texelFetch(oldSupport, int(brickRow + bx)).x == 0u;
  }

  // Per squared distance d2 (a class of taps sharing a weight), count the
  // cloudy taps of all 32 voxels at once in a bit-sliced counter (plane k
  // holds bit k of each voxel's count): a handful of word operations per tap
  // instead of 32. The taps are unrolled at compile time (kRadius), row by
  // row, so each row's words are fetched once for all its taps.
  uint counter[kMaxD2 + 1][kCounterBits];
  [[unroll]] for (int d2 = 0; d2 <= kMaxD2; ++d2)
    [[unroll]] for (uint k = 0u; k < kCounterBits; ++k) counter[d2][k] = 0u;
  [[unroll]] for (int oz = -kRadius; oz <= kRadius; ++oz)
    [[unroll]] for (int oy = -kRadius; oy <= kRadius; ++oy) {
      if (oy * oy + oz * oz > kMaxD2) continue;
      int ty = y + oy, tz = z + oz;
      bool inside = ty >= 0 && tz >= 0 && ty < size.y && tz < size.z;  // rows outside the grid count nothing
      uint current = inside ? cldWord(w, ty, tz) : 0u;
      uint after = inside ? cldWord(w + 1, ty, tz) : 0u, before = inside ? cldWord(w - 1, ty, tz) : 0u;
      [[unroll]] for (int ox = -kRadius; ox <= kRadius; ++ox) {
        int d2 = ox * ox + oy * oy + oz * oz;
        if (d2 > kMaxD2) continue;
        // The 32 bits at x + ox for this word's voxels.
        uint carry = ox == 0 ? current
                   : ox > 0 ? (current >> uint(ox)) | (after << uint(32 - ox))
                            : (current << uint(-ox)) | (before >> uint(32 + ox));
        [[unroll]] for (uint k = 0u; k < kCounterBits; ++k) {
          uint next = counter[d2][k] & carry;
          counter[d2][k] ^= carry;
          carry = next;
        }
      }
    }

  // sum = weight * count over the classes in increasing distance, as the CPU
  // sums them (a distance no tap has adds weight * 0, which changes no sum).
  float sum[32];
  [[unroll]] for (uint b = 0u; b < 32u; ++b) sum[b] = 0.0;
  [[unroll]] for (int d2 = 0; d2 <= kMaxD2; ++d2) {
    float weight = texelFetch(weights, d2).x;
    // Transposed 8 voxels at a time: byte j of `counts` is the count of voxel
    // b + 8 j (kCounterBits fits a byte); 0.93 of the time of a bit at a time.
    [[unroll]] for (uint b = 0u; b < 8u; ++b) {
      uint counts = 0u;
      [[unroll]] for (uint k = 0u; k < kCounterBits; ++k) counts |= ((counter[d2][k] >> b) & 0x01010101u) << k;
      [[unroll]] for (uint j = 0u; j < 4u; ++j) sum[b + 8u * j] += weight * float((counts >> (8u * j)) & 0xffu);
    }
  }

  // Rows of the pair buffers are padded to whole words (32 voxels), so the
  // 32 results go out as 8 (half) or 16 (float) wide stores.
  uint base = row * realWords * 32u + uint(w) * 32u;
  if (oldEmpty) {
    bool anyDensity = false;
    [[unroll]] for (uint b = 0u; b < 32u; ++b) anyDensity = anyDensity || sum[b] != 0.0;
    if (!anyDensity) return;  // (0, 0) already
  }
  bool fresh = reset || oldEmpty;  // nothing to read: the old current is 0 or gone
  float scale = pc.scale.x;
  if (kPairFormat == kPairHalf) {
    [[unroll]] for (uint q = 0u; q < 8u; ++q) {
      uint at = base / 4u + q;
      uvec4 old = fresh ? uvec4(0u) : texelFetch(oldPairs, int(at));
      // A pair's old current (its high half) becomes its previous (low half)
      // as bits, with no conversion.
      uvec4 current;
      [[unroll]] for (uint c = 0u; c < 4u; ++c) current[c] = densityHalfBits(sum[q * 4u + c] * scale) << 16u;
      halfPairs[at] = current | ((reset ? current : old) >> 16u);
    }
  } else {
    [[unroll]] for (uint q = 0u; q < 16u; ++q) {
      uint at = base / 2u + q;
      vec4 old = fresh ? vec4(0.0) : uintBitsToFloat(texelFetch(oldPairs, int(at)));
      float a = sum[q * 2u] * scale, b = sum[q * 2u + 1u] * scale;
      floatPairs[at] = vec4(reset ? a : old.y, a, reset ? b : old.w, b);
    }
  }
}
