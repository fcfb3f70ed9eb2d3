#version 460
// Test shader: copies a sampled image to the attachment (nearest texel) and
// adds kBlueSteps / 255 to blue (a specialization constant).
layout(constant_id = 0) const uint kBlueSteps = 1u;
layout(set = 0, binding = 0) uniform sampler2D source;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() {
  vec4 texel = texelFetch(source, ivec2(gl_FragCoord.xy), 0);
  color = vec4(texel.rg, texel.b + float(kBlueSteps) / 255.0, 1.0);
}
