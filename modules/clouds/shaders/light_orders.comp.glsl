#version 460
// One axis pass of an iteration of the orders model's scattering orders (light_orders.h; scatteringOrdersCpu is the
// reference), for the sun's light and the sky's together: X moves towards the fixed point of X = A(J + albedo X),
// over-relaxed, J the light scattered once (the sun's: albedo / 4 pi times the light; the sky's, per unit sky
// radiance: albedo times the visibility), A the mean over the six axis directions of the radiance a cell's centre
// receives along them, each cell letting its transmittance along the axis through and adding its source times one
// minus that. An invocation walks its column forwards, then backwards: the x and y passes add both walks into the
// running sums, the z pass adds its own and leaves the new X, in the orders buffer (read again by the next iteration),
// the sun's in the light image's first channel and the sky's in the sky image (the march's).
// The density, the light and the visibility come from the visibility's scratch (light_visibility.h); X only changes
// in the z pass, after every column of the iteration's x and y passes read it, and each z column writes its own cells
// after reading them.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "light_columns.glsl"

layout(local_size_x = kVisibilityWorkgroup, local_size_y = kVisibilityWorkgroup) in;
layout(set = 0, binding = 0, rgba32f) uniform image3D lightImage;  // the z pass's
layout(set = 0, binding = 1) uniform samplerBuffer scratchTexels;  // the visibility's: density, light
layout(set = 0, binding = 4) uniform samplerBuffer visibilities;   // the visibility's, a float a cell
layout(set = 0, binding = 2) buffer Orders { vec4 orders[]; };     // per cell: the sun's X and running sum, the sky's
layout(set = 0, binding = 3, r32f) uniform writeonly image3D skyImage;  // the z pass's: the sky's X
// The same buffer through an RGBA32F view: what earlier dispatches wrote (X, and the running sums of the passes
// before) is read with texel fetches; only the backward walk's reads of its own forward walk's sums are storage
// loads. On lavapipe storage loads from a buffer the loop also stores to run lane by lane: with them the iteration
// took 1.3-1.6x as long at a 64^3 light and 1.4-1.9x at 128^3 (docs/clouds_rendering.md).
layout(set = 0, binding = 5) uniform samplerBuffer ordersTexels;
layout(push_constant) uniform Push { LightOrdersPush pc; };
layout(constant_id = 0) const uint kPass = 0u;  // 0, 1, 2: along x, y, z

ivec3 size;

int cellIndex(ivec3 cell) { return cell.x + size.x * (cell.y + size.y * cell.z); }

// X of the sun and of the sky as the last iteration left them: 0 before a first light's first iteration (a select,
// not a product: the buffer holds whatever memory did). No invocation writes X before it has read it for the last time
// in the dispatch, so the fetch sees the last iteration's.
vec2 lastOrders(int i) { return pc.optics.z == 0.0 ? vec2(0.0) : texelFetch(ordersTexels, i).xz; }

// A cell's sources (the sun's, the sky's), and its transmittance along the axis and over half of it.
struct Terms {
  vec2 source;
  float whole, halfway;
};
Terms cellTerms(int i) {
  vec2 texel = texelFetch(scratchTexels, i).xy;
  Terms t;
  t.source = vec2(pc.optics.y * texel.y, pc.optics.w * texelFetch(visibilities, i).x) + pc.optics.z * lastOrders(i);
  t.halfway = exp(-0.5 * pc.optics.x * texel.x);
  t.whole = t.halfway * t.halfway;
  return t;
}

void main() {
  size = ivec3(pc.size.xyz);
  Column column;
  if (!columnOfInvocation(size, int(kPass), int(pc.rows.x), column)) return;
  vec2 carried = vec2(0.0);  // the radiance leaving the last cell walked, towards the next
  for (int j = 0; j < column.cells; ++j) {
    int i = cellIndex(cellOfColumn(column, j));
    Terms t = cellTerms(i);
    vec2 centre = carried * t.halfway + t.source * (1.0 - t.halfway);
    carried = carried * t.whole + t.source * (1.0 - t.whole);
    orders[i].yw = (kPass == 0u ? vec2(0.0) : texelFetch(ordersTexels, i).yw) + centre;  // the sums of the passes before
  }
  carried = vec2(0.0);
  for (int j = column.cells - 1; j >= 0; --j) {
    ivec3 cell = cellOfColumn(column, j);
    int i = cellIndex(cell);
    Terms t = cellTerms(i);
    vec2 sum = orders[i].yw + carried * t.halfway + t.source * (1.0 - t.halfway);  // its own forward walk's: a load
    carried = carried * t.whole + t.source * (1.0 - t.whole);
    if (kPass < 2u) {
      orders[i].yw = sum;
    } else {
      vec2 last = lastOrders(i), x = max(vec2(0.0), last + kOrdersOverRelaxation * (sum / 6.0 - last));
      orders[i].xz = x;
      vec4 light = imageLoad(lightImage, cell);
      imageStore(lightImage, cell, vec4(x.x, light.yzw));
      imageStore(skyImage, cell, vec4(x.y));
    }
  }
}
