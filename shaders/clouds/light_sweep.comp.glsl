#version 460
// One slice of the light volume (see modules/clouds/light/light_volume.h):
// light = light at the predecessor (bilinear in the previous slice, 1 outside
// the box) times T + albedo (1 - T) F for the segment between them, with the
// segment's density sampled at its midpoint. Mirrors lightVolumeCpu().
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"

layout(local_size_x = kLightWorkgroupX, local_size_y = kLightWorkgroupY) in;

layout(set = 0, binding = 0) uniform sampler3D densityPairs;  // linear, transparent-black border
layout(set = 0, binding = 1) writeonly buffer Light { float light[]; };
// The same buffer as float texels: the previous slice is read through it (on
// lavapipe a texel fetch is one gather, a storage-buffer load a loop over the
// SIMD lanes; docs/render_graph.md, "Texel buffers").
layout(set = 0, binding = 2) uniform samplerBuffer lightIn;
layout(push_constant) uniform Push { LightSweepPush pc; };

uint indexOf(ivec3 q) { return (uint(q.z) * pc.size.y + uint(q.y)) * pc.size.x + uint(q.x); }

float lightAt(int a, int b, int c, int sliceIndex, int u, int v) {
  ivec3 size = ivec3(pc.size.xyz);
  if (u < 0 || v < 0 || u >= size[b] || v >= size[c]) return 1.0;
  ivec3 q;
  q[a] = sliceIndex;
  q[b] = u;
  q[c] = v;
  return texelFetch(lightIn, int(indexOf(q))).x;
}

void main() {
  int a = int(pc.axes.x), b = int(pc.axes.y), c = int(pc.axes.z);
  ivec3 size = ivec3(pc.size.xyz);
  ivec2 uv = ivec2(gl_GlobalInvocationID.xy);
  if (uv.x >= size[b] || uv.y >= size[c]) return;
  int s = int(pc.size.w);
  ivec3 q;
  q[a] = s;
  q[b] = uv.x;
  q[c] = uv.y;
  vec3 step = pc.step.xyz;
  int predecessor = s + int(step[a]);
  float incoming = 1.0;
  if (predecessor >= 0 && predecessor < size[a]) {
    vec3 from = vec3(q) + step;
    float u = from[b], v = from[c];
    int u0 = int(floor(u)), v0 = int(floor(v));
    float fu = u - float(u0), fv = v - float(v0);
    incoming = mix(mix(lightAt(a, b, c, predecessor, u0, v0), lightAt(a, b, c, predecessor, u0 + 1, v0), fu),
                   mix(lightAt(a, b, c, predecessor, u0, v0 + 1), lightAt(a, b, c, predecessor, u0 + 1, v0 + 1), fu), fv);
  }
  vec3 uvw = (vec3(q) + 0.5 * step + 0.5) / vec3(size);
  float density = blendDensityPair(textureLod(densityPairs, uvw, 0.0).rg, pc.optics.w);
  float transmittance = exp(-pc.optics.x * density * pc.step.w);
  light[indexOf(q)] = incoming * (transmittance + pc.optics.y * (1.0 - transmittance) * pc.optics.z);
}
