// What the passes that walk the light grid a column an invocation share (light_visibility.comp.glsl,
// light_orders.comp.glsl): a pass walks along one world axis, its invocations cover the other two; a dispatch may
// walk a part of them, its rows (the invocations' y) from `firstRow` on (columnRows in light_visibility.h).
#ifndef LIGHT_COLUMNS_GLSL
#define LIGHT_COLUMNS_GLSL

int along(ivec3 v, ivec3 axis) { return v.x * axis.x + v.y * axis.y + v.z * axis.z; }

// A column of `size` cells along `axis`, or none past the grid's edge: its first cell, the one-hot step along it
// (a vector indexed by a push constant would live in private memory on lavapipe) and its length. The invocations'
// x runs along the lowest other axis: neighbouring lanes touch neighbouring cells.
struct Column {
  ivec3 base, step;
  int cells;
};
bool columnOfInvocation(ivec3 size, int axis, int firstRow, out Column column) {
  ivec3 eB = ivec3(equal(ivec3(axis == 0 ? 1 : 0), ivec3(0, 1, 2)));
  ivec3 eC = ivec3(equal(ivec3(axis == 2 ? 1 : 2), ivec3(0, 1, 2)));
  ivec2 uv = ivec2(gl_GlobalInvocationID.xy) + ivec2(0, firstRow);
  column.step = ivec3(equal(ivec3(axis), ivec3(0, 1, 2)));
  column.base = uv.x * eB + uv.y * eC;
  column.cells = along(size, column.step);
  return uv.x < along(size, eB) && uv.y < along(size, eC);
}
ivec3 cellOfColumn(Column column, int j) { return column.base + j * column.step; }

#endif
