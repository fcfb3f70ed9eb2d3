// Reading a tiny cloud's slot of the atlas (tiny_cloud_atlas.h), for the
// batched march and the batched shadow. Needs shared/cloud_render_interface.h.
#ifndef TINY_CLOUD_ATLAS_GLSL
#define TINY_CLOUD_ATLAS_GLSL

// Box coordinates to the atlas's for a copy of `cells` texels from the slot's first, held within their texel
// centres: a slot's filter never reaches its neighbours. Short of the end centres by 1/64 of a texel, where the
// filter would weigh the next slot's texel by 0 (and 0 times a NaN of a slot never written is a NaN).
vec3 atlasCoordinates(vec3 box, vec3 slotOrigin, vec3 cells, vec3 atlasTexels) {
  return (slotOrigin + clamp(box * cells, vec3(0.5 + 1.0 / 64.0), cells - 0.5 - 1.0 / 64.0)) / atlasTexels;
}

#endif
