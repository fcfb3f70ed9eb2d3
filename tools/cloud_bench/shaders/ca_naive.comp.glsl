#version 460
// Benchmark baseline: the same automaton with one 32-bit word per voxel
// (bits: hum 0, act 1, cld 2, ext 3, timer 8..15) and one invocation per
// voxel, the way it is usually first written, but reading through texel-buffer
// views as the bit-packed step does (uint texels). No wind.
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kBenchWorkgroupSize) in;
layout(set = 0, binding = 0) uniform usamplerBuffer stateIn;
layout(set = 0, binding = 1) writeonly buffer StateOut { uint stateOut[]; };
layout(set = 0, binding = 2) uniform usamplerBuffer codes;  // growth | extinction << 8, per voxel
layout(push_constant) uniform Push { NaiveCaPush pc; };
// The rule is a specialization constant, as in the packed step: lavapipe runs
// both sides of a branch on a uniform value (the inactive one masked), so a
// rule read from push constants would also fetch the other rules' neighbours.
layout(constant_id = 0) const uint kRule = kRuleFan2014;

ivec3 size;

uint cell(ivec3 p) {
  if (any(lessThan(p, ivec3(0))) || any(greaterThanEqual(p, size))) return 0u;
  return texelFetch(stateIn, (p.z * size.y + p.y) * size.x + p.x).x;
}

// OR of bit `b` over the rule's neighbours.
bool neighbourhood(ivec3 p, uint b) {
  uint f = cell(p + ivec3(1, 0, 0)) | cell(p + ivec3(-1, 0, 0)) | cell(p + ivec3(0, -1, 0));
  if (kRule == kRuleFan2014) {
    f |= cell(p + ivec3(0, 0, -1));
  } else {
    f |= cell(p + ivec3(0, 1, 0)) | cell(p + ivec3(0, 0, -1));
    if (kRule == kRuleDobashi)
      f |= cell(p + ivec3(0, 0, 1)) | cell(p + ivec3(2, 0, 0)) | cell(p + ivec3(-2, 0, 0)) | cell(p + ivec3(0, 0, 2)) |
           cell(p + ivec3(0, 0, -2)) | cell(p + ivec3(0, -2, 0));
  }
  return ((f >> b) & 1u) != 0u;
}

// The two-stage random event of one voxel (shared/clouds_interface.h).
bool fires(uint v, ivec3 p, uint stream, uint threshold) {
  uint word = uint(p.z * size.y + p.y) * caWordsPerRow(uint(size.x)) + uint(p.x) / 32u;
  return caVoxelFires(pc.random.x, pc.random.z, word, uint(p.x) % 32u, v, stream, caStreamLevels(pc.thresholds.w, stream),
                      threshold);
}

void main() {
  size = ivec3(pc.size.xyz);
  uint v = gl_GlobalInvocationID.x;
  if (v >= uint(size.x * size.y * size.z)) return;
  ivec3 p = ivec3(int(v) % size.x, (int(v) / size.x) % size.y, int(v) / (size.x * size.y));
  uint s = texelFetch(stateIn, int(v)).x;
  bool hum = (s & 1u) != 0u, act = (s & 2u) != 0u, cld = (s & 4u) != 0u, ext = (s & 8u) != 0u;
  uint timer = (s >> 8u) & 0xffu;
  bool fAct = neighbourhood(p, 1u), fExt = neighbourhood(p, 3u);
  uint code = texelFetch(codes, int(v)).x;
  uint growth = code & 0xffu, extinction = (code >> 8u) & 0xffu;
  bool rAct = fires(v, p, kStreamAct, growth * pc.thresholds.y);
  bool rHum = fires(v, p, kStreamHum, growth * pc.thresholds.x);
  bool rExt = fires(v, p, kStreamExt, extinction * pc.thresholds.z);
  uint delay = pc.random.y;
  bool dissolve = delay == 0u ? ext : timer == 1u;
  bool actN = !act && hum && (fAct || rAct);
  bool humN = (hum && !act) || rHum;
  bool extN = !ext && cld && (fExt || rExt);
  bool cldN = (cld || act) && !dissolve;
  uint timerN = delay == 0u ? 0u : (ext && timer == 0u) ? delay : (timer > 0u ? timer - 1u : 0u);
  stateOut[v] = uint(humN) | (uint(actN) << 1u) | (uint(cldN) << 2u) | (uint(extN) << 3u) | (timerN << 8u);
}
