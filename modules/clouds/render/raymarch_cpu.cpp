#include "modules/clouds/render/raymarch_cpu.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modules/clouds/light/light_volume.h"

namespace clouds {

double sampleLight(const std::vector<double>& light, const GridSize& size, const glm::dvec3& uvw) {
  const glm::dvec3 n(size.x, size.y, size.z);
  const glm::dvec3 p = glm::clamp(uvw * n - 0.5, glm::dvec3(0.0), n - 1.0);
  const glm::ivec3 base = glm::min(glm::ivec3(glm::floor(p)), glm::ivec3(n) - 1);
  const glm::dvec3 f = p - glm::dvec3(base);
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 i = glm::min(base + glm::ivec3(corner & 1, (corner >> 1) & 1, corner >> 2), glm::ivec3(n) - 1);
    const double w = ((corner & 1) ? f.x : 1 - f.x) * ((corner & 2) ? f.y : 1 - f.y) * ((corner & 4) ? f.z : 1 - f.z);
    sum += w * light[size.index(i.x, i.y, i.z)];
  }
  return sum;
}

CpuMarch marchRayCpu(const CpuCloud& cloud, const CpuSky& sky, const glm::dvec3& origin, const glm::dvec3& direction,
                     double sceneDistance, const CloudQuality& quality, double jitter) {
  CpuMarch result;
  const glm::dvec3 boxMax = cloud.boxMin + cloud.boxSize;
  double near = -std::numeric_limits<double>::infinity(), far = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double t0 = (cloud.boxMin[a] - origin[a]) / direction[a], t1 = (boxMax[a] - origin[a]) / direction[a];
    near = std::max(near, std::min(t0, t1));
    far = std::min(far, std::max(t0, t1));
  }
  const double start = std::max(near, 0.0), end = std::min(far, sceneDistance);
  if (!(end > start)) return result;

  const glm::dvec3 cell = cloud.boxSize / glm::dvec3(cloud.grid.x, cloud.grid.y, cloud.grid.z);
  const glm::dvec3 rate = glm::abs(direction) / cell;  // as marchStepLength, in double
  const double step = 1.0 / (quality.samplesPerVoxel * std::max({rate.x, rate.y, rate.z}));
  const Scattering& s = cloud.scattering;
  const glm::dvec3 sunLight = sky.sunRadiance * M_PI;
  const glm::dvec3 ambientLight = sky.ambientRadiance * s.ambient;
  const double cosTheta = glm::dot(direction, sky.sunDirection);

  for (unsigned i = 0; i < quality.maxSteps; ++i) {
    const double t = start + (i + jitter) * step;
    if (t >= end || result.transmittance < quality.transmittanceCutoff) break;
    const glm::dvec3 uvw = (origin + t * direction - cloud.boxMin) / cloud.boxSize;
    const double density = sampleDensity(cloud.density, cloud.grid, uvw);
    if (density <= 1e-4) continue;
    const double segment = std::min(step, end - t);
    const double stepTransmittance = std::exp(-s.extinction * density * segment);
    const double light = sampleLight(cloud.light, cloud.lightGrid, uvw);
    double sunShare = 0.0, a = 1.0, b = 1.0, c = 1.0;
    for (int octave = 0; octave < s.multiple.octaves; ++octave) {
      Phase scaled = s.phase;
      scaled.g1 *= c;
      scaled.g2 *= c;
      sunShare += b * scaled.evaluate(cosTheta) * std::pow(light, a);
      a *= s.multiple.attenuation;
      b *= s.multiple.contribution;
      c *= s.multiple.eccentricity;
    }
    const glm::dvec3 scattered = s.albedo * (sunLight * sunShare + ambientLight * glm::mix(0.35, 1.0, uvw.y));
    result.radiance += result.transmittance * scattered * (1.0 - stepTransmittance);
    result.transmittance *= stepTransmittance;
    result.transmittances.push_back(result.transmittance);
    ++result.samples;
  }
  if (result.transmittance < quality.transmittanceCutoff) result.transmittance = 0.0;
  return result;
}

}  // namespace clouds
