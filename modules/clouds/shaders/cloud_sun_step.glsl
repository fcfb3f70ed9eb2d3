// The escape models' sun light at a march sample (mirrored in C++ by
// render/raymarch_cpu.cpp's sunLogLightCpu): the light volume's a step
// towards the sun, and the density of that step at its own resolution.
// Needs shared/clouds_interface.h (blendDensityPair) and
// shared/cloud_render_interface.h (densityCoordinates).
#ifndef CLOUD_SUN_STEP_GLSL
#define CLOUD_SUN_STEP_GLSL

// The escape models' step towards the sun from a march sample: xyz one light cell's length (the shortest axis's)
// along `sun`, in box coordinates, w its optical depth at density 1 (`extinction` per metre).
vec4 sunStepOf(vec3 sun, vec3 boxSize, vec3 lightCells, float extinction) {
  vec3 cellMetres = boxSize / lightCells;
  float cell = min(min(cellMetres.x, cellMetres.y), cellMetres.z);
  return vec4(sun * cell / boxSize, extinction * cell);
}

// log2 of the sun's light at box point `box` in the escape models: the light volume's one step towards the sun
// (sunStepOf) times what the density between lets through, sampled at its midpoint. The light volume is
// interpolated between its rays and cells, which is furthest off at the sunlit skin, no deeper than a cell: the
// step takes that cell from the density at its own resolution (docs/clouds_rendering.md, "Multiple scattering").
float sunLogLight(sampler3D lightVolume, sampler3D densityPairs, vec3 box, vec4 sunStep, uint orientation, float blend) {
  float density = blendDensityPair(texture(densityPairs, densityCoordinates(box + 0.5 * sunStep.xyz, orientation)).rg, blend);
  return texture(lightVolume, box + sunStep.xyz).a - density * sunStep.w * kLog2E;
}

#endif
