#version 460
// Benchmark baseline: moves as many bytes as a CA step reads and writes, and
// does nothing else (the device's memory ceiling for that traffic).
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kBenchWorkgroupSize) in;
layout(set = 0, binding = 0) readonly buffer Source { uvec4 source[]; };
layout(set = 0, binding = 1) writeonly buffer Target { uvec4 target[]; };
layout(push_constant) uniform Push { CopyBaselinePush pc; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.counts.x) return;
  uvec4 v = source[i];
  for (uint k = 1u; k < pc.counts.y; ++k) v ^= source[i + k * pc.counts.x];
  target[i] = v;
}
