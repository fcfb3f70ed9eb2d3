// One cloud's shadow in the sun-space map (cloud_shadow.frag.glsl), shared by
// the shaders that read the cloud's light from different sources: the
// texel's ray towards the sun meets the box; the light the light volume holds
// where the ray leaves the box on the ground side is the share of the sun's
// light the cloud passes (its forward scattering included, as the march
// lights the cloud itself; its own share, without the shadow of other
// clouds). Drawn with dst *= alpha, so the map holds the product over the
// clouds, each counted once. Expects `shadow` (CloudShadowPush: the map's
// frame) and, before it is included:
//   vec3 shadowBoxMin(), shadowBoxSize()   the cloud's box;
//   float shadowOwnShare(vec3 box)         the light volume's second channel at box coordinates.
layout(location = 0) out vec4 outColor;

void main() {
  vec2 uv = gl_FragCoord.xy / vec2(shadow.size.xy);
  vec3 point = shadow.origin.xyz + (uv.x - 0.5) * shadow.axisU.xyz + (uv.y - 0.5) * shadow.axisV.xyz;
  vec3 sun = shadow.sun.xyz, boxMin = shadowBoxMin(), boxSize = shadowBoxSize();
  vec2 hit = intersectBox(point, sun, boxMin, boxMin + boxSize);
  float visibility = 1.0;
  // The smaller parameter is where the ray, coming from the sun, leaves the box.
  // The cloud's own share (.g): the product over the clouds then counts each once.
  if (hit.y > hit.x) visibility = shadowOwnShare((point + hit.x * sun - boxMin) / boxSize);
  outColor = vec4(0.0, 0.0, 0.0, visibility);
}
