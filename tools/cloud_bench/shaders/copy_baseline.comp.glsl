#version 460
// Benchmark baseline: moves as many bytes as a CA step reads and writes, and
// does nothing else (the device's memory ceiling for that traffic). It reads
// either through a texel-buffer view, as the step does, or with storage-buffer
// loads (lavapipe: a gather against a bounds-checked loop over the lanes).
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kBenchWorkgroupSize) in;
layout(constant_id = 0) const bool kTexelReads = true;
layout(set = 0, binding = 0) uniform usamplerBuffer sourceTexels;  // the same bytes as `source`
layout(set = 0, binding = 1) readonly buffer Source { uvec4 source[]; };
layout(set = 0, binding = 2) writeonly buffer Target { uvec4 target[]; };
layout(push_constant) uniform Push { CopyBaselinePush pc; };

uvec4 read(uint i) { return kTexelReads ? texelFetch(sourceTexels, int(i)) : source[i]; }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.counts.x) return;
  uvec4 v = read(i);
  for (uint k = 1u; k < pc.counts.y; ++k) v ^= read(i + k * pc.counts.x);
  if (i < pc.counts.z) v ^= read(i + pc.counts.y * pc.counts.x);
  target[i] = v;
}
