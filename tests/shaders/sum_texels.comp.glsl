#version 460
// Test shader: per row, the sum of every component of its uvec4 texels, read
// through a texel-buffer view (as the CA step reads its state).
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform usamplerBuffer texels;
layout(set = 0, binding = 1) writeonly buffer RowSums { uint rowSums[]; };
layout(push_constant) uniform Push { uint rowCount; uint texelsPerRow; } pc;

void main() {
  uint row = gl_GlobalInvocationID.x;
  if (row >= pc.rowCount) return;
  uvec4 total = uvec4(0u);
  for (int t = 0; t < int(pc.texelsPerRow); ++t) total += texelFetch(texels, int(row * pc.texelsPerRow) + t);
  rowSums[row] = total.x + total.y + total.z + total.w;
}
