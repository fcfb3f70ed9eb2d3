#version 460
// Test shader: writes a gradient into a storage image (x, y, frame) / 255.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) writeonly uniform image2D target;
layout(push_constant) uniform Push { uint frame; } pc;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(target)))) return;
  imageStore(target, p, vec4(float(p.x) / 255.0, float(p.y) / 255.0, float(pc.frame) / 255.0, 1.0));
}
