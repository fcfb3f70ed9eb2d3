#version 460
// The light volume by rays, in one dispatch (light_sweep_common.glsl;
// lightVolumeCpu's Rays is the reference). Rays leave the sun's side on a
// lattice of integer (b, c) and advance one slice per step, moving by -step
// along b and c; a cell's light is bilinear between the four rays around it
// in its slice. Each ray carries its light from slice to slice in a register,
// so slices need no dispatch or buffer round trip of their own: a workgroup
// carries kLightRays x kLightRays rays through all the slices where they
// meet the box and, after each, fills the cells whose four rays are its own
// (a tile of kLightRays - 1 a side; rays on a tile's edge are carried by both
// tiles). Compared with the per-slice sweep the light is interpolated once
// per cell instead of once per slice, so shadows blur less. A spread update
// (cloud_light_stages.cpp) carries the rays through a range of steps a
// frame, each ray's light kept in a buffer from one range to the next.
#extension GL_GOOGLE_include_directive : require
#include "light_sweep_common.glsl"

layout(local_size_x = kLightRays, local_size_y = kLightRays) in;
// false: no sunlit map, the light entering the box is 1 (lavapipe samples a
// texture on both sides of a branch, so the case is compiled out).
layout(constant_id = 1) const bool kSunlitMap = true;
// The light image the march samples, written directly (no buffer and copy).
layout(set = 0, binding = 1) uniform writeonly image3D lightImage;

const int kRays = int(kLightRays);
const int kFixed = 1 << kLightFixedBits;          // fixed-point units a cell
const int kOwned = kRays - 1;                  // cells a side a workgroup fills per slice
shared vec2 rayLight[2][kRays * kRays];        // this slice's and the last one's, by parity
// Each invocation's ray's light where the last range of steps left it (read and written once a dispatch).
layout(set = 0, binding = 2) buffer Carried { vec2 carriedLight[]; };

float entering(vec3 p) { return kSunlitMap ? sunlitAt(p) : 1.0; }

// The point (light cells) at sweep step k of a ray whose (b, c) position is `fixedPosition`.
vec3 rayPoint(int k, ivec2 fixedPosition) {
  vec2 bc = vec2(fixedPosition) / float(kFixed);
  return float(sliceOfStep(k)) * vec3(eA) + bc.x * vec3(eB) + bc.y * vec3(eC);
}

// The steps at which any of the tile's rays first ... first + kRays - 1 along one axis may be inside
// the box: the union of the first and last ray's (a ray's steps move monotonically with its index).
ivec2 tileStepsInside(int first, int fixedStep, int cells) {
  if (fixedStep == 0) return first + kRays - 1 >= 0 && first <= cells - 1 ? ivec2(0, 1 << 30) : ivec2(1, 0);
  ivec2 a = lightRayStepsInside(first, fixedStep, cells), b = lightRayStepsInside(first + kRays - 1, fixedStep, cells);
  return ivec2(min(a.x, b.x), max(a.y, b.y));
}

void main() {
  setUpAxes();
  ivec2 local = ivec2(gl_LocalInvocationID.xy);
  ivec2 fixedStep = pc.rays.xy;
  ivec2 first = pc.rays.zw + ivec2(gl_WorkGroupID.xy) * kOwned;
  ivec2 ray = first + local;
  ivec2 cells = ivec2(sizeB, sizeC);
  int steps = along(size, eA);
  ivec2 tileB = tileStepsInside(first.x, fixedStep.x, cells.x), tileC = tileStepsInside(first.y, fixedStep.y, cells.y);
  int kFirst = max(max(tileB.x, tileC.x), 0), kLast = min(min(tileB.y, tileC.y), steps - 1);
  ivec2 insideB = lightRayStepsInside(ray.x, fixedStep.x, cells.x), insideC = lightRayStepsInside(ray.y, fixedStep.y, cells.y);
  // This dispatch's steps of the tile's; a range that begins after kFirst goes on from the last range's light.
  int begin = int(pc.orientation.y), end = int(pc.orientation.z);
  int kBegin = max(kFirst, begin), kEnd = min(kLast, end - 1);
  uint carriedAt = (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * uint(kRays * kRays) + gl_LocalInvocationIndex;
  // Before kFirst no ray of the tile has entered the box; at step -1 every ray lies beyond its sun side.
  vec2 carried = begin > kFirst ? carriedLight[carriedAt] : vec2(entering(rayPoint(kFirst - 1, ray * kFixed - (kFirst - 1) * fixedStep)), 1.0);
  for (int k = kBegin; k <= kEnd; ++k) {
    vec3 p = rayPoint(k, ray * kFixed - k * fixedStep);
    carried = lightRayEntered(insideB, insideC, k) ? carried * segmentFactor(p) : vec2(entering(p), 1.0);
    int parity = k & 1;
    rayLight[parity][local.y * kRays + local.x] = carried;
    memoryBarrierShared();
    barrier();  // the next write of this parity comes after the next barrier
    // The cell whose lower rays are this invocation's: the least u with u + k step >= ray (exact integers).
    ivec2 cell = -((k * fixedStep - ray * kFixed) >> kLightFixedBits);
    vec2 f = vec2(cell * kFixed + k * fixedStep - ray * kFixed) / float(kFixed);
    if (all(lessThan(local, ivec2(kOwned))) && insideSlice(cell)) {
      int i = local.y * kRays + local.x;
      vec2 light = bilinear(rayLight[parity][i], rayLight[parity][i + 1], rayLight[parity][i + kRays], rayLight[parity][i + kRays + 1], f);
      imageStore(lightImage, cellAt(sliceOfStep(k), cell), lightTexel(light));
    }
  }
  if (kBegin <= kEnd && kEnd < kLast) carriedLight[carriedAt] = carried;  // for the next range
}
