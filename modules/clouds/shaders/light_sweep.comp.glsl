#version 460
// One slice of the light volume per dispatch (light_sweep_common.glsl): a
// cell's light is the light at its predecessor, bilinear in the slice before
// (lightVolumeCpu's PerSlice). The baseline the rays (light_rays.comp.glsl)
// are measured against, kept selectable (LightSweepMethod::PerSlice).
#extension GL_GOOGLE_include_directive : require
#include "light_sweep_common.glsl"

layout(local_size_x = kLightWorkgroupX, local_size_y = kLightWorkgroupY) in;

layout(set = 0, binding = 1) writeonly buffer Light { vec4 light[]; };  // kLightFormat texels (lightTexel)
// The same buffer as RGBA32F texels: the previous slice is read through it (on
// lavapipe a texel fetch is one gather, a storage-buffer load a loop over the
// SIMD lanes; docs/render_graph.md, "Texel buffers").
layout(set = 0, binding = 2) uniform samplerBuffer lightIn;

// The two lights at cell (slice, u, v) as the buffer holds them; beyond the grid's slice what arrives from
// outside, and 1 for the cloud's own share.
vec2 storedLightAt(int sliceIndex, int u, int v) {
  ivec3 cell = cellAt(sliceIndex, ivec2(u, v));
  if (!insideSlice(ivec2(u, v))) return vec2(sunlitAt(vec3(cell)), 1.0);
  return texelFetch(lightIn, along(cell, strides)).xy;
}

void main() {
  setUpAxes();
  ivec2 uv = ivec2(gl_GlobalInvocationID.xy);
  if (!insideSlice(uv)) return;
  int s = int(pc.size.w);
  ivec3 q = cellAt(s, uv);
  vec3 from = vec3(q) + pc.step.xyz;  // the predecessor: where the ray towards the sun crosses the previous slice
  int predecessor = s + int(along(pc.step.xyz, eA));
  vec2 incoming;
  if (predecessor < 0 || predecessor >= along(size, eA)) {
    incoming = vec2(sunlitAt(from), 1.0);
  } else {
    float u = along(from, eB), v = along(from, eC);
    int u0 = int(floor(u)), v0 = int(floor(v));
    float fu = u - float(u0), fv = v - float(v0);
    incoming = bilinear(storedLightAt(predecessor, u0, v0), storedLightAt(predecessor, u0 + 1, v0),
                        storedLightAt(predecessor, u0, v0 + 1), storedLightAt(predecessor, u0 + 1, v0 + 1), vec2(fu, fv));
  }
  light[along(q, strides)] = lightTexel(incoming * segmentFactor(vec3(q)));
}
