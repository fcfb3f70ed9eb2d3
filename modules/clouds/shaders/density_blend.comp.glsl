#version 460
// One density from a density pair at blend factor a (tools, tests, and host
// engines that want a plain density buffer); the renderer blends where it samples.
#extension GL_GOOGLE_include_directive : require
#include "shared/clouds_interface.h"

layout(local_size_x = kBlendWorkgroupSize) in;

layout(set = 0, binding = 0) readonly buffer HalfPairs { uint halfPairs[]; };
layout(set = 0, binding = 1) readonly buffer FloatPairs { vec2 floatPairs[]; };
layout(set = 0, binding = 2) writeonly buffer Density { float density[]; };
layout(push_constant) uniform Push { BlendPush pc; };
// The pair format: a specialization constant, since lavapipe would run both
// formats' loads for a format read at run time (the inactive one masked).
layout(constant_id = 0) const uint kPairFormat = kPairHalf;

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= pc.size.x) return;
  uint at = v / pc.size.z * pc.size.w + v % pc.size.z;  // pair rows are padded
  vec2 pair = kPairFormat == kPairHalf ? unpackHalf2x16(halfPairs[at]) : floatPairs[at];
  density[v] = blendDensityPair(pair, pc.blend.x);
}
