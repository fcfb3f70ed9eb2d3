#version 460
// The light volume's third channel (light_visibility.h; visibilityVolumeCpu
// is the reference): the mean over the six axis directions of a light cell's
// transmittance to the box's faces. One dispatch per axis, x, y then z, an
// invocation per column of cells along it; a cell's depth towards the low
// face is the cells before it and half its own, towards the high face the
// rest of the column. Between the passes a scratch buffer holds, per cell,
// the density (sampled once, by the x pass: a trilinear sample of the pair
// is the most costly thing here on lavapipe) and a running value, and per
// column along x its whole depth:
// - x: one walk; the cell's density and its depth towards the low face, then the column's total;
// - y: a walk for the column's total, then one that turns the running value into the x and y terms' sum;
// - z: the same, leaving the visibility and log2 of the light in the light image (lightTexel), and the light in
//   the running value's place and the visibility in a region of its own for the orders model's passes.
// Only the z pass touches the light image: its loads and stores (every component of a texel, its address and
// format) cost lavapipe several times a buffer's one-component store or a texel-view fetch, and the passes had
// kept their sums in the image's spare channels: 38 ms for a 128^3 light, now ... .
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "shared/clouds_interface.h"
#include "light_columns.glsl"

layout(local_size_x = kVisibilityWorkgroup, local_size_y = kVisibilityWorkgroup) in;
layout(set = 0, binding = 0) uniform sampler3D densityPairs;       // linear, transparent-black border
layout(set = 0, binding = 1, rgba32f) uniform image3D lightImage;  // the z pass's: x, y the sweep's
layout(set = 0, binding = 2) writeonly buffer Scratch { vec2 scratch[]; };
layout(set = 0, binding = 3) uniform samplerBuffer scratchTexels;  // the same buffer, RG32F: read before written
layout(push_constant) uniform Push { LightVisibilityPush pc; };
// 0: the x pass (samples the density), 1: the y pass, 2: the z pass (leaves the visibility). A specialization
// constant: lavapipe runs both sides of a branch, so a uniform one would sample the density in every pass.
layout(constant_id = 0) const uint kPass = 0u;

ivec3 size;

int cellIndex(ivec3 cell) { return cell.x + size.x * (cell.y + size.y * cell.z); }
// Where the depth of the x column through `cell` is kept, after the cells.
int xColumnIndex(ivec3 cell) { return size.x * size.y * size.z + cell.y + size.y * cell.z; }

float sampledDensity(ivec3 cell) {
  vec3 uvw = densityCoordinates((vec3(cell) + 0.5) / vec3(size), pc.size.w);
  return blendDensityPair(textureLod(densityPairs, uvw, 0.0).rg, pc.optics.y);
}

// A cell's two transmittances along one axis, from its density sums towards the low face and in all.
float bothWays(float low, float total, float depthPerDensity) {
  return exp(-depthPerDensity * low) + exp(-depthPerDensity * max(total - low, 0.0));
}

void main() {
  size = ivec3(pc.size.xyz);
  Column column;
  if (!columnOfInvocation(size, int(kPass), int(pc.rows.x), column)) return;
  ivec3 base = column.base, eA = column.step;
  int cells = column.cells;
  float depthPerDensity = pc.optics.x;
  if (kPass == 0u) {
    float before = 0.0;  // density summed over the cells below j
    for (int j = 0; j < cells; ++j) {
      ivec3 cell = base + j * eA;
      float density = sampledDensity(cell);
      scratch[cellIndex(cell)] = vec2(density, before + 0.5 * density);
      before += density;
    }
    scratch[xColumnIndex(base)].x = before;
    return;
  }
  float total = 0.0;
  for (int j = 0; j < cells; ++j) total += texelFetch(scratchTexels, cellIndex(base + j * eA)).x;
  float before = 0.0;
  for (int j = 0; j < cells; ++j) {
    ivec3 cell = base + j * eA;
    int i = cellIndex(cell);
    vec2 texel = texelFetch(scratchTexels, i).xy;  // density, and the x pass's low depth or the x and y terms
    float terms = bothWays(before + 0.5 * texel.x, total, depthPerDensity);
    before += texel.x;
    if (kPass == 1u) {
      float xTotal = texelFetch(scratchTexels, xColumnIndex(cell)).x;
      scratch[i].y = bothWays(texel.y, xTotal, pc.optics.z) + terms;
    } else {
      vec4 light = imageLoad(lightImage, cell);
      float visibility = (texel.y + terms) / 6.0;
      imageStore(lightImage, cell, vec4(light.xy, visibility, log2(max(light.x, kMinLight))));
      // The orders model's first scattering, the sun's and the sky's (light_orders.comp.glsl).
      scratch[i].y = light.x;
      uint cells = uint(size.x * size.y * size.z), pair = visibilityRegionPair(cells, uint(size.y * size.z)) + uint(i) / 2u;
      scratch[pair][i & 1] = visibility;
    }
  }
}
