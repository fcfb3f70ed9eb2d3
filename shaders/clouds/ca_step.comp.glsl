#version 460
// One step of the cloud cellular automaton on bit-packed state (32 voxels per
// word along x, 4 words per invocation). Mirrors CpuAutomaton::step exactly;
// see docs/clouds_simulation.md for the rules.
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kCaWorkgroupSize) in;

layout(set = 0, binding = 0) readonly buffer StateIn { uvec4 stateIn[]; };
layout(set = 0, binding = 1) writeonly buffer StateOut { uvec4 stateOut[]; };
// Per-voxel threshold codes, one byte a voxel, 2 uvec4 per state word.
layout(set = 0, binding = 2) readonly buffer GrowthCodes { uvec4 growthCodes[]; };
layout(set = 0, binding = 3) readonly buffer ExtinctionCodes { uvec4 extinctionCodes[]; };
layout(set = 0, binding = 4) readonly buffer WindRates { uint windRates[]; };
layout(push_constant) uniform Push { CaStepPush pc; };

uint sizeX, sizeY, sizeZ, groupsPerRow, groupsPerPlane;

// A row segment of one plane after advection: the group's 4 words and the
// words just before and after it in the row (0 outside the row).
struct Row {
  uvec4 words;
  uint before;
  uint after;
};

uint windShift(int y) { return pc.random.z != 0u ? caWindShift(windRates[y], pc.random.y) : 0u; }

// The pre-step group that advection moves onto (gx, y, z); false for cells
// outside the grid (dropped terms) or empty inflowing air.
bool sourceRow(int y, int z, out uint rowGroup) {
  if (y < 0 || z < 0 || y >= int(sizeY) || z >= int(sizeZ)) return false;
  int from = z - int(windShift(y));
  if (from < 0) return false;
  rowGroup = (uint(from) * sizeY + uint(y)) * groupsPerRow;
  return true;
}

Row loadRow(uint plane, int y, int z, uint gx, bool withEdges) {
  Row row = Row(uvec4(0u), 0u, 0u);
  uint rowGroup;
  if (!sourceRow(y, z, rowGroup)) return row;
  uint base = plane * groupsPerPlane + rowGroup;
  row.words = stateIn[base + gx];
  if (withEdges) {
    if (gx > 0u) row.before = stateIn[base + gx - 1u].w;
    if (gx + 1u < groupsPerRow) row.after = stateIn[base + gx + 1u].x;
  }
  return row;
}

// Each bit gets the value of the cell n steps towards +x (xPlus) or -x (xMinus).
uvec4 xPlus(Row r, uint n) {
  uvec4 next = uvec4(r.words.yzw, r.after);
  return (r.words >> n) | (next << (32u - n));
}
uvec4 xMinus(Row r, uint n) {
  uvec4 previous = uvec4(r.before, r.words.xyz);
  return (r.words << n) | (previous >> (32u - n));
}

// f_act / f_ext: the OR of the plane over the rule's neighbour set.
uvec4 neighbourhood(uint plane, int y, int z, uint gx, Row centre) {
  uint rule = pc.planes.w;
  uvec4 f = xPlus(centre, 1u) | xMinus(centre, 1u);
  f |= loadRow(plane, y - 1, z, gx, false).words;  // below: every rule
  if (rule == kRuleFan2014) return f | loadRow(plane, y, z - 1, gx, false).words;
  f |= loadRow(plane, y + 1, z, gx, false).words | loadRow(plane, y, z - 1, gx, false).words;
  if (rule == kRuleDobashiWind) return f;
  f |= loadRow(plane, y, z + 1, gx, false).words | xPlus(centre, 2u) | xMinus(centre, 2u);
  f |= loadRow(plane, y, z + 2, gx, false).words | loadRow(plane, y, z - 2, gx, false).words;
  return f | loadRow(plane, y - 2, z, gx, false).words;
}

uint validBits(uint word) {
  uint realWords = (sizeX + 31u) / 32u;
  if (word >= realWords) return 0u;
  uint tail = sizeX & 31u;
  return (word == realWords - 1u && tail != 0u) ? (1u << tail) - 1u : 0xffffffffu;
}

uint codeByte(uvec4 low, uvec4 high, uint bit) {
  uvec4 v = bit < 16u ? low : high;
  return (v[(bit >> 2u) & 3u] >> ((bit & 3u) * 8u)) & 0xffu;
}

void main() {
  sizeX = pc.size.x;
  sizeY = pc.size.y;
  sizeZ = pc.size.z;
  groupsPerRow = pc.size.w / kWordsPerGroup;
  groupsPerPlane = pc.planes.x / kWordsPerGroup;
  uint group = gl_GlobalInvocationID.x;
  if (group >= groupsPerPlane) return;
  uint gx = group % groupsPerRow;
  uint rowIndex = group / groupsPerRow;
  int y = int(rowIndex % sizeY);
  int z = int(rowIndex / sizeY);

  Row actRow = loadRow(kPlaneAct, y, z, gx, true);
  Row extRow = loadRow(kPlaneExt, y, z, gx, true);
  uvec4 hum = loadRow(kPlaneHum, y, z, gx, false).words;
  uvec4 act = actRow.words;
  uvec4 cld = loadRow(kPlaneCld, y, z, gx, false).words;
  uvec4 ext = extRow.words;
  uvec4 fAct = neighbourhood(kPlaneAct, y, z, gx, actRow);
  uvec4 fExt = neighbourhood(kPlaneExt, y, z, gx, extRow);

  // Random events, only where they can change the outcome.
  uvec4 needAct = ~act & hum & ~fAct;
  uvec4 needHum = ~(hum & ~act);
  uvec4 needExt = ~ext & cld & ~fExt;
  uvec4 valid;
  uvec4 rAct = uvec4(0u), rHum = uvec4(0u), rExt = uvec4(0u);
  uint stepKey = pc.random.x;
  for (uint j = 0u; j < kWordsPerGroup; ++j) {
    uint word = gx * kWordsPerGroup + j;
    valid[j] = validBits(word);
    uint todo = (needAct[j] | needHum[j] | needExt[j]) & valid[j];
    if (todo == 0u) continue;
    uint codeIndex = (uint(rowIndex) * pc.size.w + word) * 2u;
    uvec4 growthLow = growthCodes[codeIndex], growthHigh = growthCodes[codeIndex + 1u];
    uvec4 extLow = extinctionCodes[codeIndex], extHigh = extinctionCodes[codeIndex + 1u];
    uint voxelBase = (uint(z) * sizeY + uint(y)) * sizeX + word * 32u;
    while (todo != 0u) {
      uint bit = uint(findLSB(todo));
      todo &= todo - 1u;
      uint mask = 1u << bit;
      uint voxel = voxelBase + bit;
      uint growth = codeByte(growthLow, growthHigh, bit);
      uint extinction = codeByte(extLow, extHigh, bit);
      if ((needAct[j] & mask) != 0u && caRandom(stepKey, voxel, kStreamAct) < growth * pc.thresholds.y) rAct[j] |= mask;
      if ((needHum[j] & mask) != 0u && caRandom(stepKey, voxel, kStreamHum) < growth * pc.thresholds.x) rHum[j] |= mask;
      if ((needExt[j] & mask) != 0u && caRandom(stepKey, voxel, kStreamExt) < extinction * pc.thresholds.z) rExt[j] |= mask;
    }
  }

  // The extinction timer, bit-sliced over pc.planes.y planes.
  uint timerBits = pc.planes.y;
  uint delay = pc.planes.z;
  uvec4 timer[kMaxTimerBits];
  uvec4 counting = uvec4(0u), aboveOne = uvec4(0u);
  for (uint b = 0u; b < timerBits; ++b) {
    timer[b] = loadRow(kPlaneTimer0 + b, y, z, gx, false).words;
    counting |= timer[b];
    if (b > 0u) aboveOne |= timer[b];
  }
  uvec4 dissolve = timerBits == 0u ? ext : timer[0] & ~aboveOne;  // T_ext = 0: eq. 8; else timer == 1
  uvec4 start = ext & ~counting;
  uvec4 borrow = counting;  // subtract one where the timer runs
  for (uint b = 0u; b < timerBits; ++b) {
    uvec4 decremented = timer[b] ^ borrow;
    borrow &= ~timer[b];
    uvec4 loaded = ((delay >> b) & 1u) != 0u ? start : uvec4(0u);
    timer[b] = ((decremented & ~start) | loaded) & valid;
  }

  uint outGroup = (uint(z) * sizeY + uint(y)) * groupsPerRow + gx;
  stateOut[kPlaneAct * groupsPerPlane + outGroup] = ~act & hum & (fAct | rAct) & valid;   // eq. 1
  stateOut[kPlaneHum * groupsPerPlane + outGroup] = ((hum & ~act) | rHum) & valid;        // eq. 3
  stateOut[kPlaneExt * groupsPerPlane + outGroup] = ~ext & cld & (fExt | rExt) & valid;   // eq. 7
  stateOut[kPlaneCld * groupsPerPlane + outGroup] = (cld | act) & ~dissolve & valid;      // eqs. 2, 8
  for (uint b = 0u; b < timerBits; ++b) stateOut[(kPlaneTimer0 + b) * groupsPerPlane + outGroup] = timer[b];
}
