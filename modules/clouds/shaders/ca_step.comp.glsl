#version 460
// One step of the cloud cellular automaton on bit-packed state: 32 voxels per
// word along x, one group of 4 words (128 voxels, a uvec4) per invocation;
// groups are stored column by column (BitLayout), so neighbouring invocations
// read neighbouring memory. Mirrors CpuAutomaton::step exactly;
// docs/clouds_simulation.md has the rules.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "shared/clouds_interface.h"

layout(local_size_x = kCaWorkgroupSize) in;

// Inputs are read through texel-buffer views (uvec4 or uint texels): on
// lavapipe a texel fetch is one vector gather, a storage-buffer load a
// bounds-checked loop over the SIMD lanes (docs/render_graph.md, "Texel buffers").
layout(set = 0, binding = 0) uniform usamplerBuffer stateIn;  // uvec4 texels
layout(set = 0, binding = 1) writeonly buffer StateOut { uvec4 stateOut[]; };
// Per-voxel threshold codes, one byte a voxel, 32 bytes (8 uint texels) per
// state word; each candidate fetches the uint holding its byte (a gather of
// the lanes' candidates, cheaper than loading the word's 32 codes up front).
layout(set = 0, binding = 2) uniform usamplerBuffer growthCodes;      // uint texels
layout(set = 0, binding = 3) uniform usamplerBuffer extinctionCodes;  // uint texels
layout(set = 0, binding = 4) uniform usamplerBuffer windRates;        // uint texels
// Two bit planes: growth code != 0, extinction code != 0 (where events can happen).
layout(set = 0, binding = 5) uniform usamplerBuffer eventMasks;       // uvec4 texels
layout(push_constant) uniform Push { CaStepPush pc; };
// Per cloud, fixed for its life: specialization constants, so the timer
// loops have constant bounds and the rule's branches fold away.
layout(constant_id = 0) const uint kTimerBits = 0u;  // planes of the extinction timer (BitLayout::timerBits)
layout(constant_id = 1) const uint kRule = kRuleFan2014;
// Candidate levels of the random streams (caCandidates): constant trip counts.
layout(constant_id = 2) const uint kLevelsHum = 0u;
layout(constant_id = 3) const uint kLevelsAct = 0u;
layout(constant_id = 4) const uint kLevelsExt = 0u;
layout(constant_id = 5) const bool kWind = false;  // height-dependent advection (10% of a still cloud's step to test for)

uint sizeX, sizeY, sizeZ, groupsPerRow, groupsPerPlane, rowsPerPlane, zeroRow;

// The pre-step row that advection moves onto row (y, z): the zero row for
// cells outside the grid (dropped terms) or inflowing empty air.
uint sourceRow(int y, int z) {
  if (y < 0 || z < 0 || y >= int(sizeY) || z >= int(sizeZ)) return zeroRow;
  int from = z;
  if (kWind) from -= int(caWindShift(texelFetch(windRates, y).x, pc.random.y));
  return from < 0 ? zeroRow : uint(from) * sizeY + uint(y);
}

uint groupIndex(uint row, uint gx) { return gx * rowsPerPlane + row; }
uvec4 load(uint plane, uint row, uint gx) { return texelFetch(stateIn, int(plane * groupsPerPlane + groupIndex(row, gx))); }

// Each bit gets the value of the cell n steps towards +x (shiftPlus) or -x.
uvec4 shiftPlus(uvec4 words, uint after, uint n) { return (words >> n) | (uvec4(words.yzw, after) << (32u - n)); }
uvec4 shiftMinus(uvec4 words, uint before, uint n) { return (words << n) | (uvec4(before, words.xyz) >> (32u - n)); }

// The code of voxel `bit` of the word whose codes start at uint texel `first`.
uint codeOf(usamplerBuffer codes, uint first, uint bit) {
  return (texelFetch(codes, int(first + (bit >> 2u))).x >> ((bit & 3u) * 8u)) & 0xffu;
}

// The bits of the group's words that are voxels of the grid (padding stays 0).
uvec4 validBits(uint gx) {
  uvec4 word = gx * kWordsPerGroup + uvec4(0u, 1u, 2u, 3u);
  uint realWords = caWordsPerRow(sizeX);
  uint tail = sizeX & 31u;
  uvec4 valid = mix(uvec4(0u), uvec4(0xffffffffu), lessThan(word, uvec4(realWords)));
  uint last = tail != 0u ? (1u << tail) - 1u : 0xffffffffu;
  return mix(valid, uvec4(last), equal(word, uvec4(realWords - 1u)));
}

// The candidates of one stream in the group that fire (caFires). One loop
// over the four words' candidates, lowest word first: a SIMD lane waits for
// the busiest lane's count over the group, not for the busiest count of each
// word in turn (0.89-0.91 of the step's time against a loop per word). The
// selects pick by constant component index (a dynamic one spills to memory).
// `firstCode` is each word's first code texel, `firstVoxel` its first voxel.
uvec4 fireCandidates(usamplerBuffer codes, uvec4 todo, uint stream, uint levels, uint unit, uvec4 firstCode,
                     uvec4 firstVoxel) {
  uint stepKey = pc.random.x;
  uvec4 fired = uvec4(0u);
  while ((todo.x | todo.y | todo.z | todo.w) != 0u) {
    bvec4 busy = notEqual(todo, uvec4(0u));
    uint j = busy.x ? 0u : busy.y ? 1u : busy.z ? 2u : 3u;
    uint word = busy.x ? todo.x : busy.y ? todo.y : busy.z ? todo.z : todo.w;
    uint code = busy.x ? firstCode.x : busy.y ? firstCode.y : busy.z ? firstCode.z : firstCode.w;
    uint voxel = busy.x ? firstVoxel.x : busy.y ? firstVoxel.y : busy.z ? firstVoxel.z : firstVoxel.w;
    uint bit = uint(findLSB(word));
    uvec4 candidate = mix(uvec4(0u), uvec4(1u << bit), equal(uvec4(j), uvec4(0u, 1u, 2u, 3u)));
    todo &= ~candidate;
    if (caFires(stepKey, voxel + bit, stream, levels, codeOf(codes, code, bit) * unit)) fired |= candidate;
  }
  return fired;
}

// Random events of one group: bit set where the stream's event fires
// (caCandidates4 over the group's four words, then caFires for each
// candidate). `firstWord` numbers the group's first word across the grid
// without padding, `firstVoxel` its first voxel.
void randomEvents(uvec4 needAct, uvec4 needHum, uvec4 needExt, uint here, uint firstWord, uint firstVoxel,
                  out uvec4 rAct, out uvec4 rHum, out uvec4 rExt) {
  uint wordKey = pc.random.w;
  uvec4 words = firstWord + uvec4(0u, 1u, 2u, 3u);
  uvec4 codes = (here * kWordsPerGroup + uvec4(0u, 1u, 2u, 3u)) * 8u;  // each word's first code texel
  uvec4 voxels = firstVoxel + uvec4(0u, 32u, 64u, 96u);
  rHum = fireCandidates(growthCodes, caCandidates4(needHum, wordKey, words, kStreamHum, kLevelsHum), kStreamHum,
                        kLevelsHum, pc.thresholds.x, codes, voxels);
  rAct = fireCandidates(growthCodes, caCandidates4(needAct, wordKey, words, kStreamAct, kLevelsAct), kStreamAct,
                        kLevelsAct, pc.thresholds.y, codes, voxels);
  rExt = fireCandidates(extinctionCodes, caCandidates4(needExt, wordKey, words, kStreamExt, kLevelsExt), kStreamExt,
                        kLevelsExt, pc.thresholds.z, codes, voxels);
}

void main() {
  sizeX = pc.size.x;
  sizeY = pc.size.y;
  sizeZ = pc.size.z;
  groupsPerRow = pc.size.w / kWordsPerGroup;
  groupsPerPlane = pc.planes.x / kWordsPerGroup;
  rowsPerPlane = sizeY * sizeZ + 1u;
  zeroRow = sizeY * sizeZ;
  uint here = gl_GlobalInvocationID.x;
  if (here >= groupsPerPlane) return;
  uint rowIndex = here % rowsPerPlane, gx = here / rowsPerPlane;
  if (rowIndex == zeroRow) return;  // stays zero
  int y = int(rowIndex % sizeY), z = int(rowIndex / sizeY);

  // Source rows after advection, for the cell's own row and the rule's neighbours.
  uint centre = sourceRow(y, z), below = sourceRow(y - 1, z), upwind = sourceRow(y, z - 1);
  bool first = gx == 0u, last = gx + 1u == groupsPerRow;

  uvec4 hum = load(kPlaneHum, centre, gx), act = load(kPlaneAct, centre, gx);
  uvec4 cld = load(kPlaneCld, centre, gx), ext = load(kPlaneExt, centre, gx);
  // The words just before and after the group in its row (x neighbours).
  uint actBefore = 0u, actAfter = 0u, extBefore = 0u, extAfter = 0u;
  if (!first) {
    actBefore = load(kPlaneAct, centre, gx - 1u).w;
    extBefore = load(kPlaneExt, centre, gx - 1u).w;
  }
  if (!last) {
    actAfter = load(kPlaneAct, centre, gx + 1u).x;
    extAfter = load(kPlaneExt, centre, gx + 1u).x;
  }

  // f_act / f_ext: the OR over the rule's neighbour set.
  uvec4 fAct = shiftPlus(act, actAfter, 1u) | shiftMinus(act, actBefore, 1u) | load(kPlaneAct, below, gx) |
               load(kPlaneAct, upwind, gx);
  uvec4 fExt = shiftPlus(ext, extAfter, 1u) | shiftMinus(ext, extBefore, 1u) | load(kPlaneExt, below, gx) |
               load(kPlaneExt, upwind, gx);
  if (kRule != kRuleFan2014) {
    uint above = sourceRow(y + 1, z);
    fAct |= load(kPlaneAct, above, gx);
    fExt |= load(kPlaneExt, above, gx);
    if (kRule == kRuleDobashi) {
      uint downwind = sourceRow(y, z + 1), upwind2 = sourceRow(y, z - 2), downwind2 = sourceRow(y, z + 2);
      uint below2 = sourceRow(y - 2, z);
      fAct |= shiftPlus(act, actAfter, 2u) | shiftMinus(act, actBefore, 2u) | load(kPlaneAct, downwind, gx) |
              load(kPlaneAct, upwind2, gx) | load(kPlaneAct, downwind2, gx) | load(kPlaneAct, below2, gx);
      fExt |= shiftPlus(ext, extAfter, 2u) | shiftMinus(ext, extBefore, 2u) | load(kPlaneExt, downwind, gx) |
              load(kPlaneExt, upwind2, gx) | load(kPlaneExt, downwind2, gx) | load(kPlaneExt, below2, gx);
    }
  }

  uvec4 valid = validBits(gx);
  uvec4 rAct = uvec4(0u), rHum = uvec4(0u), rExt = uvec4(0u);
  if (pc.thresholds.x != 0u || pc.thresholds.y != 0u || pc.thresholds.z != 0u) {
    // Only where events can happen (the shape) and can change the outcome.
    uvec4 growthMask = texelFetch(eventMasks, int(here)) & valid;
    uvec4 extinctionMask = texelFetch(eventMasks, int(groupsPerPlane + here)) & valid;
    uvec4 needAct = pc.thresholds.y != 0u ? caNeedAct(hum, act, fAct, growthMask) : uvec4(0u);
    uvec4 needHum = pc.thresholds.x != 0u ? caNeedHum(hum, act, growthMask) : uvec4(0u);
    uvec4 needExt = pc.thresholds.z != 0u ? caNeedExt(cld, ext, fExt, extinctionMask) : uvec4(0u);
    if (any(notEqual(needAct | needHum | needExt, uvec4(0u))))
      randomEvents(needAct, needHum, needExt, here,
                   (uint(z) * sizeY + uint(y)) * caWordsPerRow(sizeX) + gx * kWordsPerGroup,
                   (uint(z) * sizeY + uint(y)) * sizeX + gx * kWordsPerGroup * 32u, rAct, rHum, rExt);
  }

  // The extinction timer, bit-sliced over kTimerBits planes (read twice rather
  // than kept in a private array, which lavapipe would spill to memory).
  uint delay = pc.planes.z;
  uvec4 counting = uvec4(0u), aboveOne = uvec4(0u), timer0 = uvec4(0u);
  [[unroll]] for (uint b = 0u; b < kTimerBits; ++b) {
    uvec4 plane = load(kPlaneTimer0 + b, centre, gx);
    counting |= plane;
    if (b == 0u) timer0 = plane; else aboveOne |= plane;
  }
  uvec4 dissolve = kTimerBits == 0u ? ext : timer0 & ~aboveOne;  // T_ext = 0: eq. 8; else timer == 1
  uvec4 start = ext & ~counting;
  uvec4 borrow = counting;  // subtract one where the timer runs, load T_ext where it starts
  [[unroll]] for (uint b = 0u; b < kTimerBits; ++b) {
    uvec4 plane = load(kPlaneTimer0 + b, centre, gx);
    uvec4 decremented = plane ^ borrow;
    borrow &= ~plane;
    uvec4 loaded = ((delay >> b) & 1u) != 0u ? start : uvec4(0u);
    stateOut[(kPlaneTimer0 + b) * groupsPerPlane + here] = ((decremented & ~start) | loaded) & valid;
  }
  stateOut[kPlaneAct * groupsPerPlane + here] = ~act & hum & (fAct | rAct) & valid;   // eq. 1
  stateOut[kPlaneHum * groupsPerPlane + here] = ((hum & ~act) | rHum) & valid;        // eq. 3
  stateOut[kPlaneExt * groupsPerPlane + here] = ~ext & cld & (fExt | rExt) & valid;   // eq. 7
  stateOut[kPlaneCld * groupsPerPlane + here] = (cld | act) & ~dissolve & valid;      // eqs. 2, 8
}
