#include "modules/clouds/light/light_volume.h"

#include <algorithm>
#include <cmath>

#include "modules/clouds/render/cloud_orientation.h"
#include "shared/cloud_render_interface.h"

namespace clouds {
namespace {

// Bilinear in a slice at fractional (u, v) of its axes b, c; what arrives from outside beyond it.
double slice(const std::vector<double>& light, const GridSize& size, const LightSweepGeometry& g, int sliceIndex,
             double u, double v, const SunlitFunction& sunlit) {
  const int nb = static_cast<int>(size[g.b]), nc = static_cast<int>(size[g.c]);
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  const double fu = u - u0, fv = v - v0;
  auto at = [&](int iu, int iv) {
    int index[3];
    index[g.a] = sliceIndex;
    index[g.b] = iu;
    index[g.c] = iv;
    if (iu < 0 || iv < 0 || iu >= nb || iv >= nc) return sunlit(glm::dvec3(index[0], index[1], index[2]));
    return light[size.index(index[0], index[1], index[2])];
  };
  return (at(u0, v0) * (1 - fu) + at(u0 + 1, v0) * fu) * (1 - fv) + (at(u0, v0 + 1) * (1 - fu) + at(u0 + 1, v0 + 1) * fu) * fv;
}

double stepFactor(double density, double metres, const Scattering& s) {
  const double transmittance = std::exp(-s.extinction * density * metres);
  return transmittance + s.albedo * (1.0 - transmittance) * s.forwardFraction();
}

}  // namespace

LightSweepGeometry LightSweepGeometry::make(const GridSize& light, const glm::dvec3& boxSize, const glm::dvec3& sun) {
  LightSweepGeometry g;
  const glm::dvec3 cells(light.x, light.y, light.z);
  const glm::dvec3 direction = sun * cells / boxSize;  // towards the sun, in light cells per metre of travel
  g.a = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (std::abs(direction[axis]) > std::abs(direction[g.a])) g.a = axis;
  g.b = (g.a + 1) % 3;
  g.c = (g.a + 2) % 3;
  g.towardsPlus = direction[g.a] < 0.0;  // light travels away from the sun
  g.step = direction / std::abs(direction[g.a]);
  constexpr int kFixed = 1 << shared::kLightFixedBits;
  for (int i = 0; i < 2; ++i) {
    const int axis = i == 0 ? g.b : g.c;
    g.fixedStep[i] = static_cast<int>(std::lround(g.step[axis] * kFixed));
    g.step[axis] = static_cast<double>(g.fixedStep[i]) / kFixed;
    const int drift = (static_cast<int>(light[g.a]) - 1) * g.fixedStep[i];
    g.firstRay[i] = shared::lightFloorDivide(std::min(0, drift), kFixed);
    g.lastRay[i] = shared::lightFloorDivide((static_cast<int>(light[axis]) - 1) * kFixed + std::max(0, drift), kFixed);
  }
  g.segment = 1.0 / std::abs(direction[g.a]);  // |sun| = 1: metres travelled per cell along a
  return g;
}

GridSize lightGridSize(const GridSize& density, double scale) {
  auto scaled = [&](uint32_t n) { return std::max(1u, static_cast<uint32_t>(std::ceil(n * scale))); };
  return {scaled(density.x), scaled(density.y), scaled(density.z)};
}

double sampleDensity(const std::vector<float>& density, const GridSize& size, const glm::dvec3& uvw) {
  const glm::dvec3 n(size.x, size.y, size.z);
  const glm::dvec3 p = uvw * n - 0.5;
  const glm::dvec3 base = glm::floor(p);
  const glm::dvec3 f = p - base;
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 i = glm::ivec3(base) + glm::ivec3(corner & 1, (corner >> 1) & 1, corner >> 2);
    if (i.x < 0 || i.y < 0 || i.z < 0 || i.x >= int(size.x) || i.y >= int(size.y) || i.z >= int(size.z)) continue;
    const double w = ((corner & 1) ? f.x : 1 - f.x) * ((corner & 2) ? f.y : 1 - f.y) * ((corner & 4) ? f.z : 1 - f.z);
    sum += w * density[size.index(i.x, i.y, i.z)];
  }
  return sum;
}

double lightScaleFor(const GridSize& density, const glm::dvec3& boxSize, double extinction, double scale, double maxDepth) {
  if (!(maxDepth > 0.0) || !(extinction > 0.0)) return scale;
  while (scale > 0.25) {
    const double coarser = scale * 0.5;
    const GridSize cells = lightGridSize(density, coarser);
    const double widest = std::max({boxSize.x / cells.x, boxSize.y / cells.y, boxSize.z / cells.z});
    const bool keepsCells =
        std::max({cells.x, cells.y, cells.z}) >= kMinCoarsenedLightCells && std::min({cells.x, cells.y, cells.z}) >= 8;
    // The tolerance keeps a cell of exactly maxDepth (the default cloud's at 1/2) from falling either way by rounding.
    if (!keepsCells || widest * extinction > maxDepth * (1.0 + 1e-9)) break;
    scale = coarser;
  }
  return scale;
}

uint32_t lightStepSamples(const GridSize& density, const GridSize& light) {
  double spans = 1.0;
  for (int a = 0; a < 3; ++a) spans = std::max(spans, static_cast<double>(density[a]) / light[a]);
  return std::clamp(static_cast<uint32_t>(std::ceil(0.5 * spans - 1e-9)), 1u, shared::kMaxLightStepSamples);
}

namespace {

struct SweepInputs {
  const std::vector<float>& density;
  const GridSize& densitySize;
  const GridSize& lightSize;
  const Scattering& scattering;
  const SunlitFunction& sunlit;
  uint32_t orientation;
  LightSweepGeometry g;
  uint32_t samples;  // a step's (lightStepSamples)

  int sliceOfStep(int k) const { return g.towardsPlus ? k : static_cast<int>(lightSize[g.a]) - 1 - k; }
  // The factor of the segment from point q's predecessor to q (light cells), its density the mean of `samples`
  // evenly spaced along it (one: its midpoint).
  double factor(const glm::dvec3& q) const {
    const glm::dvec3 cells(lightSize.x, lightSize.y, lightSize.z);
    double rho = 0.0;
    for (uint32_t s = 0; s < samples; ++s)
      rho += sampleDensity(density, densitySize, densityCoordinates((q + (s + 0.5) / samples * g.step + 0.5) / cells, orientation));
    return stepFactor(rho / samples, g.segment, scattering);
  }
  glm::dvec3 point(int sliceIndex, double u, double v) const {
    glm::dvec3 q;
    q[g.a] = sliceIndex;
    q[g.b] = u;
    q[g.c] = v;
    return q;
  }
};

std::vector<double> perSliceCpu(const SweepInputs& in) {
  const LightSweepGeometry& g = in.g;
  const GridSize& size = in.lightSize;
  std::vector<double> light(size.voxels(), 1.0);
  const int na = static_cast<int>(size[g.a]);
  for (int k = 0; k < na; ++k) {
    const int s = in.sliceOfStep(k);
    const int predecessor = s + static_cast<int>(g.step[g.a]);
    const bool inside = predecessor >= 0 && predecessor < na;
    for (int iv = 0; iv < int(size[g.c]); ++iv)
      for (int iu = 0; iu < int(size[g.b]); ++iu) {
        const glm::dvec3 q = in.point(s, iu, iv);
        const glm::dvec3 from = q + g.step;
        const double incoming = inside ? slice(light, size, g, predecessor, from[g.b], from[g.c], in.sunlit) : in.sunlit(from);
        light[size.index(int(q.x), int(q.y), int(q.z))] = incoming * in.factor(q);
      }
  }
  return light;
}

// As light_rays.comp.glsl does it, over all rays at once.
std::vector<double> raysCpu(const SweepInputs& in) {
  const LightSweepGeometry& g = in.g;
  const GridSize& size = in.lightSize;
  constexpr int kFixed = 1 << shared::kLightFixedBits;
  const int na = static_cast<int>(size[g.a]);
  const glm::ivec2 cells(size[g.b], size[g.c]);
  // The rays around every cell: those below it, and one more.
  const glm::ivec2 first = g.firstRay, count = g.lastRay - g.firstRay + 2;
  auto position = [&](int ray, int k, int i) { return ray * kFixed - k * g.fixedStep[i]; };
  std::vector<double> carried(std::size_t(count.x) * count.y);  // at step -1, beyond the box's sun side
  for (int j = 0; j < count.y; ++j)
    for (int i = 0; i < count.x; ++i)
      carried[std::size_t(j) * count.x + i] = in.sunlit(in.point(in.sliceOfStep(-1), double(position(first.x + i, -1, 0)) / kFixed,
                                                                double(position(first.y + j, -1, 1)) / kFixed));
  std::vector<glm::ivec2> insideB(count.x), insideC(count.y);
  for (int i = 0; i < count.x; ++i) insideB[i] = shared::lightRayStepsInside(first.x + i, g.fixedStep[0], cells.x);
  for (int j = 0; j < count.y; ++j) insideC[j] = shared::lightRayStepsInside(first.y + j, g.fixedStep[1], cells.y);
  std::vector<double> light(size.voxels());
  for (int k = 0; k < na; ++k) {
    const int s = in.sliceOfStep(k);
    for (int j = 0; j < count.y; ++j)
      for (int i = 0; i < count.x; ++i) {
        const glm::dvec3 p =
            in.point(s, double(position(first.x + i, k, 0)) / kFixed, double(position(first.y + j, k, 1)) / kFixed);
        double& ray = carried[std::size_t(j) * count.x + i];
        ray = shared::lightRayEntered(insideB[i], insideC[j], k) ? ray * in.factor(p) : in.sunlit(p);
      }
    for (int v = 0; v < cells.y; ++v)
      for (int u = 0; u < cells.x; ++u) {
        const int xb = u * kFixed + k * g.fixedStep[0], xc = v * kFixed + k * g.fixedStep[1];
        const int rb = shared::lightFloorDivide(xb, kFixed), rc = shared::lightFloorDivide(xc, kFixed);
        const double fb = double(xb - rb * kFixed) / kFixed, fc = double(xc - rc * kFixed) / kFixed;
        auto at = [&](int di, int dj) { return carried[std::size_t(rc - first.y + dj) * count.x + (rb - first.x + di)]; };
        const glm::dvec3 q = in.point(s, u, v);
        light[size.index(int(q.x), int(q.y), int(q.z))] =
            (at(0, 0) * (1 - fb) + at(1, 0) * fb) * (1 - fc) + (at(0, 1) * (1 - fb) + at(1, 1) * fb) * fc;
      }
  }
  return light;
}

}  // namespace

std::vector<double> lightVolumeCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                   const glm::dvec3& boxSize, const glm::dvec3& sun, const Scattering& scattering,
                                   const SunlitFunction& sunlit, uint32_t orientation, LightSweepMethod method) {
  const SweepInputs in{density, densitySize, lightSize, scattering, sunlit, orientation,
                       LightSweepGeometry::make(lightSize, boxSize, sun),
                       lightStepSamples(orientedGrid(densitySize, orientation), lightSize)};
  return method == LightSweepMethod::Rays ? raysCpu(in) : perSliceCpu(in);
}

double lightAtPointCpu(const std::vector<float>& density, const GridSize& densitySize, const glm::dvec3& boxSize,
                       const glm::dvec3& uvw, const glm::dvec3& sun, const Scattering& scattering, double stepMetres) {
  // Walk towards the sun in metres until leaving the box; the product commutes.
  glm::dvec3 p = uvw * boxSize;
  double light = 1.0;
  for (int guard = 0; guard < 1000000; ++guard) {
    const glm::dvec3 next = p + sun * stepMetres;
    const glm::dvec3 mid = 0.5 * (p + next) / boxSize;
    light *= stepFactor(sampleDensity(density, densitySize, mid), stepMetres, scattering);
    p = next;
    if (glm::any(glm::lessThan(p, glm::dvec3(0.0))) || glm::any(glm::greaterThan(p, boxSize))) break;
  }
  return light;
}

}  // namespace clouds
