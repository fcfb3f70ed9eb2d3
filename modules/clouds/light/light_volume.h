#pragma once
// The light volume: the fraction of the sun's light that reaches each voxel
// through the cloud, by multiple forward scattering (Harris 2003; Fan et al.
// 2014 eqs. 9-12). Marching from the cloud's boundary towards a voxel,
//   I_k = g_(k-1) + T_(k-1) I_(k-1),  T = exp(-extinction density step),
//   g = albedo (1 - T) F I,           F = min(1, p(0) lambda),
// so each step multiplies the light by T + albedo (1 - T) F, which is at most
// 1: the light never exceeds the incident light, whatever the parameters.
//
// The volume is swept slice by slice along the sun's dominant axis; a
// voxel's predecessor is where the ray towards the sun crosses the previous
// slice, and a step's density is sampled at the segment's midpoint
// (trilinear, 0 outside the grid; lightStepSamples evenly along it where a
// light cell spans many density cells). Outside the box the light is 1, or what
// the shadow of other clouds lets through. Two ways, both on the GPU
// (light_gpu.h) and here:
// - Rays (the default): rays from the sun's side on a lattice of integer
//   (b, c) carry their light from slice to slice; a voxel's light is
//   bilinear between the four rays around it in its slice: interpolated once.
// - PerSlice (the paper's, and the baseline): a voxel's light is bilinear in
//   the previous slice's voxels at its predecessor: interpolated once per
//   slice, which blurs shadows by about a cell.
// Any sun direction works.
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "modules/clouds/light/scattering.h"
#include "modules/clouds/sim/grid.h"

namespace clouds {

enum class LightSweepMethod { Rays, PerSlice };

struct LightSweepGeometry {
  int a = 0, b = 1, c = 2;  // dominant axis, then the slice's two axes
  bool towardsPlus = true;  // slices are visited in increasing a (the sun is on the -a side)
  // Light-cell offset from a voxel to its predecessor; |step[a]| = 1, and
  // step[b], step[c] are whole multiples of 2^-16 (fixedStep of them), exact
  // in float and in the GPU's fixed-point ray positions.
  glm::dvec3 step{0.0};
  glm::ivec2 fixedStep{0};
  // The rays (light_volume's Rays) below every voxel u and sweep step k along b and c, floor(u + k step):
  // firstRay to lastRay; the rays between voxels reach one further.
  glm::ivec2 firstRay{0}, lastRay{0};
  double segment = 0.0;  // metres from a voxel to its predecessor

  static LightSweepGeometry make(const GridSize& light, const glm::dvec3& boxSize, const glm::dvec3& sunDirection);
};

// Light-grid size for a resolution scale (1, 1/2, 1/4, and 1/8 for a coarse level of detail) of the density grid.
GridSize lightGridSize(const GridSize& density, double scale);

// A coarsened light keeps at least this many cells along its longest side (and 8 along every side).
inline constexpr uint32_t kMinCoarsenedLightCells = 32;
// The light's resolution scale for a density grid of `density` cells (along the light's axes) over a box of
// `boxSize` metres with `extinction` per metre at density 1: `scale` halved, down to 1/4, while a light cell spans
// at most `maxDepth` optical depths along its widest side and keeps kMinCoarsenedLightCells (CloudQuality::
// lightCellDepth; 0: `scale`). A finer grid in the same box gets the light cells a coarser one has: its light costs
// as much, where a light at a fixed share of the grid costs 8x for every doubling.
double lightScaleFor(const GridSize& density, const glm::dvec3& boxSize, double extinction, double scale, double maxDepth);

// The density samples a sweep step takes along its segment, evenly spaced: one for every two density cells a light
// cell spans (along the axis where it spans most; `density` along the light's axes, cloud_orientation.h's
// orientedGrid), at least one. One sample a quarter-resolution light cell made it too bright: against the path
// tracer, light scale 1/4 measured 0.371 (bias up to 1.52) with one and 0.281 (up to 1.31) with two; at 1/2 a second
// sample changed nothing (docs/reference.md). At most kMaxLightStepSamples.
uint32_t lightStepSamples(const GridSize& density, const GridSize& light);

// Trilinear sample of a density grid at box coordinates uvw in [0, 1]^3
// (texel centres at (i + 0.5) / n, 0 outside the grid), as a sampler does.
double sampleDensity(const std::vector<float>& density, const GridSize& size, const glm::dvec3& uvw);

// The light arriving at a point outside the box, given in light cells (cell
// q's centre at q): the shadow of what lies between the box and the sun.
using SunlitFunction = std::function<double(const glm::dvec3& lightCells)>;
inline double fullSun(const glm::dvec3&) { return 1.0; }

// The swept light volume in double precision: the CPU reference of the GPU's.
// With an `orientation` (render/cloud_orientation.h) the density is turned in
// the box and `lightSize` is along the world's axes.
std::vector<double> lightVolumeCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                   const glm::dvec3& boxSize, const glm::dvec3& sunDirection, const Scattering& scattering,
                                   const SunlitFunction& sunlit = fullSun, uint32_t orientation = 0,
                                   LightSweepMethod method = LightSweepMethod::Rays);

// The same model marched exactly per voxel (small steps to the box boundary,
// no slice interpolation): what the sweep approximates.
double lightAtPointCpu(const std::vector<float>& density, const GridSize& densitySize, const glm::dvec3& boxSize,
                       const glm::dvec3& uvw, const glm::dvec3& sunDirection, const Scattering& scattering,
                       double stepMetres);

}  // namespace clouds
