#include "modules/clouds/render/raymarch_cpu.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/render/cloud_orientation.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

double sampleLight(const std::vector<double>& light, const GridSize& size, const glm::dvec3& uvw, bool logarithm) {
  const glm::dvec3 n(size.x, size.y, size.z);
  const glm::dvec3 p = glm::clamp(uvw * n - 0.5, glm::dvec3(0.0), n - 1.0);
  const glm::ivec3 base = glm::min(glm::ivec3(glm::floor(p)), glm::ivec3(n) - 1);
  const glm::dvec3 f = p - glm::dvec3(base);
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 i = glm::min(base + glm::ivec3(corner & 1, (corner >> 1) & 1, corner >> 2), glm::ivec3(n) - 1);
    const double w = ((corner & 1) ? f.x : 1 - f.x) * ((corner & 2) ? f.y : 1 - f.y) * ((corner & 4) ? f.z : 1 - f.z);
    const double value = light[size.index(i.x, i.y, i.z)];
    sum += w * (logarithm ? std::log2(std::max(value, static_cast<double>(shared::kMinLight))) : value);
  }
  return sum;
}

double sunLogLightCpu(const CpuCloud& cloud, const glm::dvec3& uvw, const glm::dvec3& sunDirection) {
  const glm::dvec3 cellMetres = cloud.boxSize / glm::dvec3(cloud.lightGrid.x, cloud.lightGrid.y, cloud.lightGrid.z);
  const GridSize world = orientedGrid(cloud.grid, cloud.orientation);
  const glm::dvec3 densityMetres = cloud.boxSize / glm::dvec3(world.x, world.y, world.z);
  const double cell = std::min({cellMetres.x, cellMetres.y, cellMetres.z});
  const double ratio = cell / std::min({densityMetres.x, densityMetres.y, densityMetres.z});
  const double length = ratio > 1.5 && ratio < 3.0 ? 2.0 * cell : cell;  // as sunStepOf
  const glm::dvec3 step = sunDirection * length / cloud.boxSize;
  double density = 0.0;
  for (const double at : {0.25, 0.75})  // the middles of the step's halves
    density += 0.5 * sampleDensity(cloud.density, cloud.grid, densityCoordinates(uvw + at * step, cloud.orientation));
  return sampleLight(cloud.light, cloud.lightGrid, uvw + step, true) - cloud.scattering.extinction * length * density * M_LOG2E;
}

namespace {

// What cloud `c` adds at `p`: its extinction (m^-1) and scattered radiance per unit extinction.
struct Source {
  double sigma = 0.0;
  glm::dvec3 scattered{0.0};
};

Source sourceAt(const CpuCloud& c, const CpuSky& sky, const glm::dvec3& p, double cosTheta) {
  const glm::dvec3 uvw = (p - c.boxMin) / c.boxSize;
  Source source;
  if (glm::any(glm::lessThan(uvw, glm::dvec3(0.0))) || glm::any(glm::greaterThan(uvw, glm::dvec3(1.0)))) return source;
  const double density = sampleDensity(c.density, c.grid, densityCoordinates(uvw, c.orientation));
  if (density <= 1e-4) return source;
  const Scattering& s = c.scattering;
  const bool escape = s.multiple.escapes();
  // The escape model interpolates the light's log2, as the light image's fourth channel holds it, a step towards the sun.
  const double light = escape ? std::exp2(sunLogLightCpu(c, uvw, sky.sunDirection)) : sampleLight(c.light, c.lightGrid, uvw);
  const double visibility = escape ? sampleLight(c.visibility, c.lightGrid, uvw) : 1.0;
  // Escape: the octaves past single scattering fade where light escapes through the surface nearby.
  const double escaping = escape ? 1.0 - powerOfShare(visibility, s.multiple.escape) : 1.0;
  double sunShare = 0.0;
  for (int octave = 0; octave < s.multiple.octaves; ++octave) {
    Phase scaled = s.phase;
    const double g = s.multiple.octaveAsymmetry(octave);
    scaled.g1 *= g;
    scaled.g2 *= g;
    const double term = s.multiple.octaveWeight(octave, s.albedo) * scaled.evaluate(cosTheta) *
                        powerOfShare(light, s.multiple.octaveExponent(octave, s.albedo, s.phase.meanCosine()));
    sunShare += octave == 0 ? term : escaping * term;
  }
  const bool orders = s.multiple.model == ScatteringModel::Orders;
  if (orders) sunShare += s.multiple.orders * sampleLight(c.orders, c.lightGrid, uvw);
  const double skyShare = orders   ? visibility + sampleLight(c.skyOrders, c.lightGrid, uvw)
                          : escape ? escapeSkyLight(visibility, s.albedo, s.phase.meanCosine())
                                   : glm::mix(0.35, 1.0, uvw.y);
  source.sigma = s.extinction * density;
  source.scattered = s.albedo * (sky.sunRadiance * M_PI * sunShare + sky.ambientRadiance * s.ambient * skyShare);
  return source;
}

}  // namespace

CpuMarch marchRayCpu(const CpuCloud& cloud, const CpuSky& sky, const glm::dvec3& origin, const glm::dvec3& direction,
                     double sceneDistance, const CloudQuality& quality, double jitter) {
  const CpuCloud* clouds[] = {&cloud};
  return marchCloudsCpu(clouds, sky, origin, direction, sceneDistance, quality, jitter);
}

CpuMarch marchCloudsCpu(std::span<const CpuCloud* const> clouds, const CpuSky& sky, const glm::dvec3& origin,
                        const glm::dvec3& direction, double sceneDistance, const CloudQuality& quality, double jitter) {
  CpuMarch result;
  for (const CpuCloud* cloud : clouds) {
    const MultipleScattering& m = cloud->scattering.multiple;
    if (m.escapes() && cloud->visibility.size() != cloud->light.size())
      throw std::logic_error("marchRayCpu: the escape and orders models need the visibility");
    if (m.model == ScatteringModel::Orders && cloud->orders.size() != cloud->light.size())
      throw std::logic_error("marchRayCpu: the orders model needs the scattering orders");
  }
  double start = std::numeric_limits<double>::infinity(), end = 0.0, step = std::numeric_limits<double>::infinity();
  for (const CpuCloud* cloud : clouds) {
    const glm::dvec3 boxMax = cloud->boxMin + cloud->boxSize;
    double near = -std::numeric_limits<double>::infinity(), far = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double t0 = (cloud->boxMin[a] - origin[a]) / direction[a], t1 = (boxMax[a] - origin[a]) / direction[a];
      near = std::max(near, std::min(t0, t1));
      far = std::min(far, std::max(t0, t1));
    }
    if (!(far > std::max(near, 0.0))) continue;
    start = std::min(start, std::max(near, 0.0));
    end = std::max(end, far);
    const GridSize cells = orientedGrid(cloud->grid, cloud->orientation);
    const glm::dvec3 cell = cloud->boxSize / glm::dvec3(cells.x, cells.y, cells.z);
    const glm::dvec3 rate = glm::abs(direction) / cell;  // as marchStepLength, in double
    step = std::min(step, 1.0 / (quality.samplesPerVoxel * std::max({rate.x, rate.y, rate.z})));
  }
  end = std::min(end, sceneDistance);
  if (!(end > start)) return result;

  const double cosTheta = glm::dot(direction, sky.sunDirection);
  for (unsigned i = 0; i < quality.maxSteps; ++i) {
    const double t = start + (i + jitter) * step;
    if (t >= end || result.transmittance < quality.transmittanceCutoff) break;
    // Several media at one point: extinctions add, sources mix by extinction.
    double sigma = 0.0;
    glm::dvec3 source(0.0);
    for (const CpuCloud* cloud : clouds) {
      const Source s = sourceAt(*cloud, sky, origin + t * direction, cosTheta);
      sigma += s.sigma;
      source += s.sigma * s.scattered;
    }
    if (sigma <= 0.0) continue;
    const double segment = std::min(step, end - t);
    const double stepTransmittance = std::exp(-sigma * segment);
    result.radiance += result.transmittance * (source / sigma) * (1.0 - stepTransmittance);
    result.transmittance *= stepTransmittance;
    result.transmittances.push_back(result.transmittance);
    ++result.samples;
  }
  if (result.transmittance < quality.transmittanceCutoff) result.transmittance = 0.0;
  return result;
}

}  // namespace clouds
