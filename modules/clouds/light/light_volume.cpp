#include "modules/clouds/light/light_volume.h"

#include <algorithm>
#include <cmath>

#include "modules/clouds/render/cloud_orientation.h"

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

std::vector<double> lightVolumeCpu(const std::vector<float>& density, const GridSize& densitySize, const GridSize& lightSize,
                                   const glm::dvec3& boxSize, const glm::dvec3& sun, const Scattering& scattering,
                                   const SunlitFunction& sunlit, uint32_t orientation) {
  const LightSweepGeometry g = LightSweepGeometry::make(lightSize, boxSize, sun);
  std::vector<double> light(lightSize.voxels(), 1.0);
  const int na = static_cast<int>(lightSize[g.a]);
  const glm::dvec3 cells(lightSize.x, lightSize.y, lightSize.z);
  for (int k = 0; k < na; ++k) {
    const int s = g.towardsPlus ? k : na - 1 - k;
    const int predecessor = s + static_cast<int>(g.step[g.a]);
    const bool inside = predecessor >= 0 && predecessor < na;
    for (int iv = 0; iv < int(lightSize[g.c]); ++iv)
      for (int iu = 0; iu < int(lightSize[g.b]); ++iu) {
        glm::dvec3 q;
        q[g.a] = s;
        q[g.b] = iu;
        q[g.c] = iv;
        const glm::dvec3 from = q + g.step;
        const double incoming = inside ? slice(light, lightSize, g, predecessor, from[g.b], from[g.c], sunlit) : sunlit(from);
        const double rho = sampleDensity(density, densitySize, densityCoordinates((q + 0.5 * g.step + 0.5) / cells, orientation));
        light[lightSize.index(int(q.x), int(q.y), int(q.z))] = incoming * stepFactor(rho, g.segment, scattering);
      }
  }
  return light;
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
