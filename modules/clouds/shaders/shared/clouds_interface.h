// The cloud simulation's constants, push-constant layouts and random numbers,
// shared by its C++ (CPU oracle, GPU drivers) and its GLSL.
#ifndef VKCLOUDS_SHARED_CLOUDS_INTERFACE_H
#define VKCLOUDS_SHARED_CLOUDS_INTERFACE_H
#include "shared/interop.h"

SHARED_BEGIN(clouds::shared)

// Neighbour sets for f_act / f_ext (engine axes: x lateral, y up, z downwind).
SHARED_CONST(uint, kRuleDobashi, 0u);      // eq. 4: x+-1, y+-1, z+-1, x+-2, z+-2, y-2
SHARED_CONST(uint, kRuleDobashiWind, 1u);  // eq. 5: x+-1, y+-1, z-1
SHARED_CONST(uint, kRuleFan2014, 2u);      // eq. 6: x+-1, y-1, z-1

// Bit-packed state: 32 voxels along x per word, rows padded to a multiple of
// 4 words so every row starts a uvec4. Planes, in order, in one buffer.
SHARED_CONST(uint, kPlaneHum, 0u);
SHARED_CONST(uint, kPlaneAct, 1u);
SHARED_CONST(uint, kPlaneCld, 2u);
SHARED_CONST(uint, kPlaneExt, 3u);
SHARED_CONST(uint, kPlaneTimer0, 4u);      // then one plane per bit of the extinction timer
SHARED_CONST(uint, kMaxTimerBits, 8u);     // T_ext <= 255
SHARED_CONST(uint, kWordsPerGroup, 4u);    // one uvec4 per invocation
SHARED_CONST(uint, kCaWorkgroupSize, 64u);

// Random streams (one 32-bit number per voxel, step and stream).
SHARED_CONST(uint, kStreamHum, 0u);
SHARED_CONST(uint, kStreamAct, 1u);
SHARED_CONST(uint, kStreamExt, 2u);
SHARED_CONST(uint, kStreamCount, 3u);

// Chris Wellons' lowbias32: a bijective 32-bit integer hash with low bias;
// caHash4 hashes four words at once (four independent chains, which a CPU
// driver overlaps: one chain alone waits on each multiply's latency).
#define CA_HASH_STEPS(x) \
  x ^= x >> 16u;         \
  x *= 0x7feb352du;      \
  x ^= x >> 15u;         \
  x *= 0x846ca68bu;      \
  x ^= x >> 16u
SHARED_FUNCTION uint caHash(uint x) {
  CA_HASH_STEPS(x);
  return x;
}
SHARED_FUNCTION uvec4 caHash4(uvec4 x) {
  CA_HASH_STEPS(x);
  return x;
}
#undef CA_HASH_STEPS

// A key per (seed, step): the host computes it once per step.
SHARED_FUNCTION uint caStepKey(uint seed, uint step) { return caHash(seed ^ caHash(step + 0x9e3779b9u)); }

// The random number of `stream` at linear voxel index `voxel` in the step
// whose key is `stepKey`; compared as an integer with a threshold.
SHARED_FUNCTION uint caRandom(uint stepKey, uint voxel, uint stream) {
  return caHash((voxel * kStreamCount + stream) ^ stepKey);
}

// Random events are drawn in two stages so the GPU hashes little where
// events are rare (docs/clouds_simulation.md, "Random events"): a voxel of
// stream s is a candidate when its bit is set in each of L_s random words of
// its 32-voxel word (probability 2^-L_s), and a candidate fires when its own
// random number, shifted right by L_s, is below its threshold t. With
// t <= 2^(32 - L_s) that is probability 2^-L_s * t 2^L_s / 2^32 = t / 2^32,
// as for one draw r < t, but only about 32 2^-L_s voxels per word need their
// own number. L_s is at most kMaxCandidateLevels.
SHARED_CONST(uint, kMaxCandidateLevels, 12u);

// The key of the per-word random words of a step.
SHARED_FUNCTION uint caWordKey(uint stepKey) { return caHash(stepKey ^ 0x68e31da4u); }

// The voxels of `need` (bits of word `word`, numbered across the grid's rows
// without padding) that are candidates of `stream` after `levels` levels.
// Stopping once no bit is left gives the same mask as all levels would.
SHARED_FUNCTION uint caCandidates(uint need, uint wordKey, uint word, uint stream, uint levels) {
  for (uint level = 0u; level < levels && need != 0u; ++level)
    need &= caHash(((word * kStreamCount + stream) * kMaxCandidateLevels + level) ^ wordKey);
  return need;
}

// caCandidates for four words at once (`word` their numbers): the same
// masks, with four hash chains the driver can overlap.
SHARED_FUNCTION uvec4 caCandidates4(uvec4 need, uint wordKey, uvec4 word, uint stream, uint levels) {
  const uvec4 first = (word * kStreamCount + stream) * kMaxCandidateLevels;
  for (uint level = 0u; level < levels && (need.x | need.y | need.z | need.w) != 0u; ++level)
    need &= caHash4((first + level) ^ wordKey);
  return need;
}

// Whether a candidate of `stream` at voxel `voxel` with threshold
// `threshold` fires (the second stage).
SHARED_FUNCTION bool caFires(uint stepKey, uint voxel, uint stream, uint levels, uint threshold) {
  return (caRandom(stepKey, voxel, stream) >> levels) < threshold;
}

// Voxel by voxel (the CPU oracle, the naive baseline): whether the voxel
// at bit `bit` of word `word` fires; `voxel` is its linear index.
SHARED_FUNCTION bool caVoxelFires(uint stepKey, uint wordKey, uint word, uint bit, uint voxel, uint stream, uint levels,
                                  uint threshold) {
  return threshold != 0u && caCandidates(1u << bit, wordKey, word, stream, levels) != 0u &&
         caFires(stepKey, voxel, stream, levels, threshold);
}

// The voxels of a word (uint) or group of words (uvec4, GLSL) whose random
// event of a stream can change the outcome, within the stream's event mask
// (`mask`: code != 0): act' = !act & hum & (f_act | r_act) needs r_act only
// where !act & hum & !f_act, and so on. ca_step.comp hashes only these; the
// benchmark counts the codes they fetch (tools/cloud_bench/code_traffic.cpp).
#define CA_NEED_FUNCTIONS(T)                                                                                        \
  SHARED_FUNCTION T caNeedAct(T hum, T act, T fAct, T mask) { return ~act & hum & ~fAct & mask; }                 \
  SHARED_FUNCTION T caNeedHum(T hum, T act, T mask) { return ~(hum & ~act) & mask; }                               \
  SHARED_FUNCTION T caNeedExt(T cld, T ext, T fExt, T mask) { return ~ext & cld & ~fExt & mask; }
CA_NEED_FUNCTIONS(uint)
#ifndef __cplusplus
CA_NEED_FUNCTIONS(uvec4)
#endif
#undef CA_NEED_FUNCTIONS

// 32-voxel words per row of a grid X voxels wide (the numbering of `word` above).
SHARED_FUNCTION uint caWordsPerRow(uint sizeX) { return (sizeX + 31u) / 32u; }

// The candidate levels of `stream` from CaStepPush::thresholds.w (8 bits a stream, in stream order).
SHARED_FUNCTION uint caStreamLevels(uint packed, uint stream) { return (packed >> (8u * stream)) & 0xffu; }

// Whole cells layer y moves downwind during step t, for a rate in 16.16
// fixed-point cells per step (at most one cell per step).
SHARED_FUNCTION uint caWindShift(uint rateFixed, uint step) {
  // floor((t + 1) R / 2^16) - floor(t R / 2^16), with t R below 2^48.
  uint hiA, loA, hiB, loB;
#ifdef __cplusplus
  const unsigned long long a = static_cast<unsigned long long>(step) * rateFixed;
  const unsigned long long b = a + rateFixed;
  hiA = static_cast<uint>(a >> 32); loA = static_cast<uint>(a);
  hiB = static_cast<uint>(b >> 32); loB = static_cast<uint>(b);
#else
  umulExtended(step, rateFixed, hiA, loA);
  umulExtended(step + 1u, rateFixed, hiB, loB);
#endif
  uint cellsA = (hiA << 16u) | (loA >> 16u);
  uint cellsB = (hiB << 16u) | (loB >> 16u);
  return cellsB - cellsA;
}

// One CA step (wind on or off is a specialization constant).
struct CaStepPush {
  uvec4 size;        // X, Y, Z, words per row (padded)
  uvec4 planes;      // words per plane, unused, T_ext, unused (timer planes and rule are specialization constants)
  uvec4 random;      // step key, step, unused, word key (caWordKey)
  uvec4 thresholds;  // per code unit: hum, act, ext (threshold = code * unit); w unused (the levels are specialization constants)
};

// Smoothing cld into a density: one invocation per state word (32 voxels).
// The result goes into a density pair (previous, current) per voxel, so the
// temporal blend happens where the density is sampled.
SHARED_CONST(uint, kDensityWorkgroupSize, 64u);
// The pair formats (density_smooth.comp's constant_id 1, density_blend.comp's 0).
SHARED_CONST(uint, kPairHalf, 0u);   // pair stored as packHalf2x16 (rg16f)
SHARED_CONST(uint, kPairFloat, 1u);  // pair stored as two floats (rg32f)
struct DensityPush {
  uvec4 size;     // X, Y, Z, unused
  uvec4 planes;   // words per state plane, rows per plane, 1 to start the history (previous = current), unused
  vec4 scale;     // x: 1 / sum of the kernel weights
  uvec4 support;  // the pair support's bricks along x and y, its brick edge; w unused (SupportPush)
  uvec4 regionFirst;  // the words smoothed: first word, layer y, slice z; unused
  uvec4 regionCount;  // their count along x (words), y, z; unused
};

// Density support for empty-space skipping: a brick is flagged when a cld bit
// lies within the kernel radius plus one voxel (trilinear reach) of it, in
// the current or the previous state; the smoothed density is 0 elsewhere.
SHARED_CONST(uint, kSupportWorkgroupSize, 64u);
struct SupportPush {
  uvec4 size;    // X, Y, Z, bricks along y (the count along x, the edge and the margin are specialization constants)
  uvec4 planes;  // words per state plane, rows per plane, 1 to start the history, unused
  // The rows of bricks computed, each along the whole x axis (the other rows
  // keep their flags): first brick y, first brick z, count along y, along z.
  uvec4 rows;
};

// Blending a density pair into one density (tools, tests, host engines).
SHARED_CONST(uint, kBlendWorkgroupSize, 64u);
struct BlendPush {
  uvec4 size;   // voxels, unused (the pair format is a specialization constant), X, pair row length (X padded to whole words)
  vec4 blend;   // x: fraction of the step interval elapsed (0: previous state, 1: current)
};

// The density at a fraction `a` of the step interval between the previous
// (pair.x) and current (pair.y) CA states. Every consumer blends with this.
SHARED_FUNCTION float blendDensityPair(vec2 pair, float a) { return pair.x * (1.0f - a) + pair.y * a; }

// The half-precision bits of a density (non-negative, below 65504), rounded
// to nearest even as packHalf2x16 rounds, in a few integer operations:
// lavapipe's packHalf2x16 and unpackHalf2x16 took about a fifth of the
// density smoothing's time at 256^3.
SHARED_FUNCTION uint densityHalfBits(float density) {
  uint bits = floatBitsToUint(density);
  if (bits < 0x38800000u) return uint(roundEven(density * 16777216.0f));  // below 2^-14: multiples of 2^-24
  uint rebiased = bits - 0x38000000u;                                       // exponent bias 127 -> 15
  return (rebiased + 0x0fffu + ((rebiased >> 13u) & 1u)) >> 13u;
}

// Benchmark baselines (tools/cloud_bench).
SHARED_CONST(uint, kBenchWorkgroupSize, 64u);
struct CopyBaselinePush {
  uvec4 counts;  // uvec4s written, whole reads per write (folded), invocations reading one more, unused
};
struct NaiveCaPush {
  uvec4 size;        // X, Y, Z, unused (the rule is a specialization constant)
  uvec4 random;      // step key, T_ext, word key, unused
  uvec4 thresholds;  // per code unit: hum, act, ext; candidate levels as in CaStepPush
};

SHARED_END

#endif
