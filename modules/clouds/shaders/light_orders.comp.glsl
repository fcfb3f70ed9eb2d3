#version 460
// One axis pass of an iteration of the orders model's scattering orders (light_orders.h; scatteringOrdersCpu is the
// reference): X moves towards the fixed point of X = A(J + albedo X), over-relaxed, J the sun's light scattered once
// (albedo / 4 pi times the light), A the mean over the six axis directions of the radiance a cell's centre receives
// along them, each cell letting its transmittance along the axis through and adding its source times one minus
// that. An invocation walks its column forwards, then backwards: the x and y passes add both walks into the running
// sum, the z pass adds its own and leaves the new X, in the orders buffer (read again by the next iteration) and in
// the light image's first channel (the march's).
// The density and the light come from the visibility's scratch (light_visibility.h: x the density, y the light the
// visibility's z pass left there); X only changes in the z pass, after every column of the iteration's x and y
// passes read it, and each z column writes its own cells after reading them.
#extension GL_GOOGLE_include_directive : require
#include "shared/cloud_render_interface.h"
#include "light_columns.glsl"

layout(local_size_x = kVisibilityWorkgroup, local_size_y = kVisibilityWorkgroup) in;
layout(set = 0, binding = 0, rgba32f) uniform image3D lightImage;  // the z pass's
layout(set = 0, binding = 1) uniform samplerBuffer scratchTexels;  // the visibility's: density, light
layout(set = 0, binding = 2) buffer Orders { vec2 orders[]; };     // per cell: X, the iteration's running sum
layout(push_constant) uniform Push { LightOrdersPush pc; };
layout(constant_id = 0) const uint kPass = 0u;  // 0, 1, 2: along x, y, z

ivec3 size;

int cellIndex(ivec3 cell) { return cell.x + size.x * (cell.y + size.y * cell.z); }

// X as the last iteration left it: 0 before a first light's first iteration (a select, not a product: the buffer
// holds whatever memory did).
float lastOrders(int i) { return pc.optics.z == 0.0 ? 0.0 : orders[i].x; }

// A cell's source, and its transmittance along the axis and over half of it.
vec3 cellTerms(int i) {
  vec2 texel = texelFetch(scratchTexels, i).xy;
  float source = pc.optics.y * texel.y + pc.optics.z * lastOrders(i);
  float halfway = exp(-0.5 * pc.optics.x * texel.x);
  return vec3(source, halfway * halfway, halfway);
}

void main() {
  size = ivec3(pc.size.xyz);
  Column column;
  if (!columnOfInvocation(size, int(kPass), column)) return;
  float carried = 0.0;  // the radiance leaving the last cell walked, towards the next
  for (int j = 0; j < column.cells; ++j) {
    int i = cellIndex(cellOfColumn(column, j));
    vec3 t = cellTerms(i);
    float centre = carried * t.z + t.x * (1.0 - t.z);
    carried = carried * t.y + t.x * (1.0 - t.y);
    orders[i].y = (kPass == 0u ? 0.0 : orders[i].y) + centre;
  }
  carried = 0.0;
  for (int j = column.cells - 1; j >= 0; --j) {
    ivec3 cell = cellOfColumn(column, j);
    int i = cellIndex(cell);
    vec3 t = cellTerms(i);
    float sum = orders[i].y + carried * t.z + t.x * (1.0 - t.z);
    carried = carried * t.y + t.x * (1.0 - t.y);
    if (kPass < 2u) {
      orders[i].y = sum;
    } else {
      float last = lastOrders(i), x = max(0.0, last + kOrdersOverRelaxation * (sum / 6.0 - last));
      orders[i].x = x;
      vec4 light = imageLoad(lightImage, cell);
      imageStore(lightImage, cell, vec4(x, light.yzw));
    }
  }
}
