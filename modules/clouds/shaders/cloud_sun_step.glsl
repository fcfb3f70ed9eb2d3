// The escape models' sun light at a march sample (mirrored in C++ by
// render/raymarch_cpu.cpp's sunLogLightCpu): the light volume's a step
// towards the sun, and the density of that step at its own resolution.
// Needs shared/clouds_interface.h (blendDensityPair) and
// shared/cloud_render_interface.h (densityCoordinates).
#ifndef CLOUD_SUN_STEP_GLSL
#define CLOUD_SUN_STEP_GLSL

// The escape models' step towards the sun from a march sample: xyz its length along `sun`, in box coordinates, w its
// optical depth at density 1 (`extinction` per metre). One light cell (the shortest axis's), two where a light cell
// spans about two of the density's (the light at half its resolution): there more of the sunlit skin, which the
// light's cells interpolate across, is taken from the density (against Mitsuba over the scene set: 0.091 -> 0.086 in
// full multiple scattering). With the light at the density's resolution two cells darkened single scattering by
// 2%, and at a quarter (a small cloud's coarse light) its eight density cells were too long for two samples.
vec4 sunStepOf(vec3 sun, vec3 boxSize, vec3 lightCells, vec3 densityCells, float extinction) {
  vec3 lightMetres = boxSize / lightCells, densityMetres = boxSize / densityCells;
  float cell = min(min(lightMetres.x, lightMetres.y), lightMetres.z);
  float densityCell = min(min(densityMetres.x, densityMetres.y), densityMetres.z);
  float length = cell > 1.5 * densityCell && cell < 3.0 * densityCell ? 2.0 * cell : cell;
  return vec4(sun * length / boxSize, extinction * length);
}

// log2 of the sun's light at box point `box` in the escape models: the light volume's one step towards the sun
// (sunStepOf) times what the density between lets through, sampled at the middles of the step's two halves. The
// light volume is interpolated between its rays and cells, which is furthest off at the sunlit skin, no deeper
// than a cell: the step takes that from the density at its own resolution (docs/clouds_rendering.md, "Multiple
// scattering").
float sunLogLight(sampler3D lightVolume, sampler3D densityPairs, vec3 box, vec4 sunStep, uint orientation, float blend) {
  float density = 0.0;
  for (int part = 0; part < 2; ++part) {
    vec3 at = densityCoordinates(box + (0.25 + 0.5 * float(part)) * sunStep.xyz, orientation);
    density += 0.5 * blendDensityPair(texture(densityPairs, at).rg, blend);
  }
  return texture(lightVolume, box + sunStep.xyz).a - density * sunStep.w * kLog2E;
}

#endif
