#version 460
// Test shader: values[i] = i * i + offset for i < count.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) writeonly buffer Values { uint values[]; };
layout(push_constant) uniform Push { uint count; uint offset; } pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < pc.count) values[i] = i * i + pc.offset;
}
