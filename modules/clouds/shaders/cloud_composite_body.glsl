// Half-resolution clouds onto the full-resolution HDR image: of the four
// nearest low-resolution texels, the ones whose scene depth matches this
// pixel's weigh most (an edge-aware upsample), so clouds stay behind the
// terrain's silhouettes. Output blended as dst = src.rgb + src.a * dst.
// Included by cloud_composite.frag.glsl, which reads the four texels' scene
// depth from the full-resolution depth, and, defining
// CLOUD_COMPOSITE_GATHERED, cloud_composite_gathered.frag.glsl, which gathers
// it from the low-resolution distances the temporal resolve wrote (the same
// values, one fetch instead of four fetches and conversions).
#include "shared/cloud_render_interface.h"

layout(set = 0, binding = 0) uniform View { CloudViewUniforms view; };
layout(set = 0, binding = 1) uniform sampler2D clouds;      // rgb radiance, a transmittance (half resolution)
layout(set = 0, binding = 2) uniform sampler2D sceneDepth;  // the host's full-resolution depth (nearest)
#ifdef CLOUD_COMPOSITE_GATHERED
// The view distance (m, +inf where the host drew nothing) of the full-resolution texel nearest each low texel's centre.
layout(set = 0, binding = 3) uniform sampler2D lowDistance;
#endif
layout(push_constant) uniform Push { CompositePush pc; };
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;
#include "cloud_view.glsl"

// View depth in metres (+inf where the host drew nothing) of the full-resolution texel nearest `at`.
float viewDepth(vec2 at) { return forwardDistance(texture(sceneDepth, at).r); }

void main() {
  float here = viewDepth(uv);
  vec2 texel = uv * pc.scale.xy - 0.5;
  vec2 base = floor(texel), f = texel - base;
  vec4 sum = vec4(0.0);
  float weights = 0.0;
#ifdef CLOUD_COMPOSITE_GATHERED
  // The 2x2 texels from base (the sampler clamps at the edges, as `at` does): w base, z +x, x +y, y +x+y.
  vec4 gathered = textureGather(lowDistance, (base + 1.0) * pc.scale.zw);
  float distances[4] = float[4](gathered.w, gathered.z, gathered.x, gathered.y);
#endif
  for (int i = 0; i < 4; ++i) {
    vec2 corner = base + vec2(i & 1, i >> 1);
    vec2 at = (clamp(corner, vec2(0.0), pc.scale.xy - 1.0) + 0.5) * pc.scale.zw;
    float bilinear = ((i & 1) != 0 ? f.x : 1.0 - f.x) * ((i >> 1) != 0 ? f.y : 1.0 - f.y);
#ifdef CLOUD_COMPOSITE_GATHERED
    float there = distances[i];
#else
    float there = viewDepth(at);  // the depth the half-resolution march stopped at
#endif
    // Relative depth agreement; sky matches sky.
    float agreement = (isinf(here) && isinf(there)) ? 1.0 : 1.0 / (1e-3 + abs(here - there) / max(min(here, there), 1.0));
    float w = bilinear * agreement + 1e-6;
    sum += w * texture(clouds, at);
    weights += w;
  }
  outColor = sum / weights;
}
