// The batched draws of tiny clouds (tiny_cloud_march.vert.glsl,
// tiny_cloud_shadow.vert.glsl): vertices 6i to 6i + 5 are two triangles over
// draw i's rectangle. Not instances: one draw of many small primitives.
#ifndef TINY_CLOUD_QUAD_GLSL
#define TINY_CLOUD_QUAD_GLSL

uint quadDraw() { return uint(gl_VertexIndex) / 6u; }

// This vertex's corner of `rect` (x0, y0, x1, y1 in normalized device coordinates).
vec4 quadCorner(vec4 rect) {
  const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 0), vec2(1, 1), vec2(0, 1));
  return vec4(mix(rect.xy, rect.zw, corners[uint(gl_VertexIndex) % 6u]), 0.0, 1.0);
}

#endif
