#pragma once
// The ray march of cloud_march.frag.glsl in double precision, for single
// pixels: the CPU reference the GPU is checked against, and where the
// numerical properties (transmittance in [0, 1], never increasing along a
// ray, finite radiance) are tested step by step. It leaves out the aerial
// perspective (test with fog density 0).
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "modules/clouds/light/scattering.h"
#include "modules/clouds/render/cloud_quality.h"
#include "modules/clouds/sim/grid.h"

namespace clouds {

struct CpuCloud {
  GridSize grid;
  std::vector<float> density;  // blended, x fastest
  GridSize lightGrid;          // along the world's axes
  std::vector<double> light;
  glm::dvec3 boxMin{0.0};
  glm::dvec3 boxSize{1.0};
  Scattering scattering;
  uint32_t orientation = 0;  // of the density in the box (cloud_orientation.h)
  std::vector<double> visibility;  // of lightGrid: the escape and orders models' (light_visibility.h)
  std::vector<double> orders;      // of lightGrid: the orders model's scattering orders X (light_orders.h)
  std::vector<double> skyOrders;   // of lightGrid: the orders model's sky orders X_sky
};

struct CpuSky {
  glm::dvec3 sunDirection{0.0, 1.0, 0.0};
  glm::dvec3 sunRadiance{1.0};      // E / pi, as CloudView has it
  glm::dvec3 ambientRadiance{0.0};  // as CloudView has it
};

struct CpuMarch {
  glm::dvec3 radiance{0.0};
  double transmittance = 1.0;
  std::vector<double> transmittances;  // after each sample that met cloud
  int samples = 0;
};

// `sceneDistance`: where the terrain stops the ray (+inf for sky). `jitter` in [0, 1).
CpuMarch marchRayCpu(const CpuCloud& cloud, const CpuSky& sky, const glm::dvec3& origin, const glm::dvec3& direction,
                     double sceneDistance, const CloudQuality& quality, double jitter = 0.0);
// Several clouds marched together, as cloud_march_cluster.frag.glsl does: from
// the nearest box entry to the farthest exit at the finest of their steps,
// extinctions added and sources mixed by extinction at each sample.
CpuMarch marchCloudsCpu(std::span<const CpuCloud* const> clouds, const CpuSky& sky, const glm::dvec3& origin,
                        const glm::dvec3& direction, double sceneDistance, const CloudQuality& quality, double jitter = 0.0);

// Trilinear with clamp-to-edge, as the light volume's sampler reads it; with `logarithm`, of the values' log2
// (at least kMinLight's), as the light image's fourth channel holds them.
double sampleLight(const std::vector<double>& light, const GridSize& size, const glm::dvec3& uvw, bool logarithm = false);

// log2 of the sun's light at box point `uvw` in the escape models, as the march takes it (cloud_sun_step.glsl):
// the light volume's (its log2, interpolated) one light cell towards the sun, less the optical depth of the
// density between (sampled at its midpoint) over ln 2.
double sunLogLightCpu(const CpuCloud& cloud, const glm::dvec3& uvw, const glm::dvec3& sunDirection);

}  // namespace clouds
