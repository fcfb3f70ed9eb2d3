#version 460
// Test shader: sums[row] = sum of values in the row (reads what fill_squares wrote).
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) readonly buffer Values { uint values[]; };
layout(set = 0, binding = 1) writeonly buffer Sums { uint sums[]; };
layout(push_constant) uniform Push { uint rows; uint width; } pc;

void main() {
  uint row = gl_GlobalInvocationID.x;
  if (row >= pc.rows) return;
  uint sum = 0;
  for (uint i = 0; i < pc.width; ++i) sum += values[row * pc.width + i];
  sums[row] = sum;
}
