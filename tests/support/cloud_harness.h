#pragma once
// Renders one cloud with the real passes into a small float target and
// mirrors it on the CPU, for GPU-vs-CPU and numerical-stability tests.
#include <memory>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "engine/gpu/buffer.h"
#include "engine/scene/camera.h"
#include "engine/scene/environment.h"
#include "modules/clouds/light/light_orders.h"
#include "modules/clouds/light/light_visibility.h"
#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/render/cloud_march_pass.h"
#include "modules/clouds/render/cloud_view.h"
#include "modules/clouds/render/raymarch_cpu.h"
#include "modules/clouds/render/static_density.h"

namespace clouds::testing {

// A further cloud of a scene.
struct HarnessCloud {
  GridSize grid{16, 12, 14};
  std::vector<float> density;  // empty: a smooth blob
  glm::dvec3 boxMin{0.0};
  glm::dvec3 boxSize{1.0};
  Scattering scattering;
  uint32_t orientation = 0;  // of the density in the box (cloud_orientation.h)
};

struct HarnessScene {
  GridSize grid{16, 12, 14};
  std::vector<float> density;       // empty: a smooth blob
  glm::dvec3 boxMin{-200.0, 800.0, -200.0};
  glm::dvec3 boxSize{400.0, 300.0, 350.0};
  Scattering scattering;
  uint32_t orientation = 0;         // of the density in the box (cloud_orientation.h)
  CloudQuality quality;             // render scale is ignored: always full resolution
  engine::Camera camera;
  engine::Environment environment;  // fog is forced off (the CPU reference has none)
  VkExtent2D extent{40, 30};
  std::vector<HarnessCloud> more;  // drawn with the first
  bool clusters = true;            // interpenetrating clouds marched together (else one by one)
};

std::vector<float> blobDensity(const GridSize& size);

struct HarnessResult {
  std::vector<glm::vec4> pixels;    // GPU: radiance, transmittance (1 where no cloud)
  std::vector<float> light;         // GPU light volume
  std::vector<double> cpuLight;     // CPU light volume
  CpuCloud cpuCloud;
  std::vector<CpuCloud> moreCpuClouds;  // HarnessScene::more
  CpuSky cpuSky;
  CloudView view;  // as the sky scene hands it to the module (sky_scene::viewOf), without haze

  // The CPU march of pixel (x, y) (through its centre, like the shader), of every cloud together.
  CpuMarch cpuPixel(uint32_t x, uint32_t y, VkExtent2D extent, const CloudQuality& quality) const;
};

class CloudHarness {
 public:
  explicit CloudHarness(engine::GpuContext& context);
  HarnessResult render(const HarnessScene& scene);

 private:
  engine::GpuContext& context_;
  CloudPipelines pipelines_;
  CloudMarchPass march_;
};

}  // namespace clouds::testing
