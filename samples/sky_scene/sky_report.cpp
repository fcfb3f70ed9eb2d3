#include "samples/sky_scene/sky_report.h"

#include <iostream>

#include "engine/gpu/device_selection.h"
#include "engine/scene/npy.h"
#include "samples/sky_scene/clouds_adapter.h"

namespace sky_scene {
namespace {

// What the module culled, ran and deferred in the last frame, and the clouds' levels of detail.
void printCloudWork(const SkyRenderer& renderer) {
  const vkclouds::FrameStats s = renderer.clouds().lastFrameStats();
  if (s.clouds == 0) return;
  double finest = 0.0, coarsest = 1.0;
  for (const vkclouds::CloudId id : renderer.cloudIds()) {
    vkclouds::CloudStatus status;
    throwOnError(renderer.clouds().cloudStatus(id, status));
    if (status.culled) continue;
    finest = std::max(finest, status.levelOfDetail);
    coarsest = std::min(coarsest, status.levelOfDetail);
  }
  std::cout << "last frame: " << s.clouds << " clouds, " << s.culled << " culled, " << s.caSteps << " CA steps, "
            << s.lightUpdates << " light updates, " << s.deferred << " with work deferred (estimated "
            << s.estimatedUpdateMs << " ms), " << s.tinyClouds << " marched together as tiny clouds";
  if (s.culled < s.clouds) std::cout << ", level of detail " << coarsest << " to " << finest;
  std::cout << "\n";
}

}  // namespace

engine::GpuContextOptions contextOptions(const Options& options) {
  engine::GpuContextOptions context;
  context.validation = options.validation || engine::validationRequestedByEnvironment();
  context.deviceName = options.device;
  return context;
}

void printDevice(const engine::GpuContext& context) {
  const auto& properties = context.properties();
  std::cout << "device: " << properties.deviceName << " (" << engine::deviceTypeName(properties.deviceType) << ")"
            << (context.validationEnabled() ? ", validation on" : "") << "\n";
}

void printClouds(const SceneSettings& scene) {
  std::cout << "clouds: " << scene.clouds.size();
  static constexpr const char* kRules[] = {"dobashi", "dobashi_wind", "fan2014"};
  if (scene.clouds.size() > 8) {  // a field: the ranges, not a line per cloud
    uint32_t fewest = UINT32_MAX, most = 0, simulated = 0;
    for (const vkclouds::CloudDesc& cloud : scene.clouds) {
      if (cloud.isStatic) continue;
      ++simulated;
      const vkclouds::Simulation& sim = cloud.simulation;
      fewest = std::min({fewest, sim.gridX, sim.gridY, sim.gridZ});
      most = std::max({most, sim.gridX, sim.gridY, sim.gridZ});
    }
    std::cout << " (" << simulated << " simulated";
    if (simulated > 0) std::cout << ", " << fewest << " to " << most << " cells a side";
    std::cout << ")\ncloud quality: " << vkclouds::describe(scene.quality) << "\n";
    return;
  }
  for (const vkclouds::CloudDesc& cloud : scene.clouds) {
    const vkclouds::Simulation& sim = cloud.simulation;
    if (cloud.isStatic) {
      const vkclouds::StaticDensity& d = cloud.staticDensity;
      std::cout << "  [static " << d.gridX << "x" << d.gridY << "x" << d.gridZ << "]";
      continue;
    }
    std::cout << "  [" << sim.gridX << "x" << sim.gridY << "x" << sim.gridZ << " " << kRules[static_cast<int>(sim.rule)]
              << ", " << sim.stepsPerSecond << " steps/s, warm-up " << sim.warmUpSteps << (sim.wind ? ", wind" : "") << "]";
  }
  std::cout << "\ncloud quality: " << vkclouds::describe(scene.quality) << "\n";
}

void writeRaw(const std::filesystem::path& file, VkExtent2D extent, const std::vector<float>& pixels) {
  engine::writeNpyFloats(file, {extent.height, extent.width, 4}, pixels);
  std::cout << "wrote " << file.string() << " (linear HDR, float32 " << extent.height << "x" << extent.width << "x4)\n";
}

int printSummary(engine::GpuContext& context, const engine::FrameRecorder& recorder, const SkyRenderer& renderer) {
  std::cout << "GPU time per pass over " << recorder.framesSubmitted() << " frame(s):\n" << recorder.stats().table();
  const std::string cloudTable = renderer.cloudStats().table();
  if (cloudTable.find('\n') + 1 < cloudTable.size())  // more than the header
    std::cout << "of which the clouds module's passes (the frames before the last):\n" << cloudTable;
  printCloudWork(renderer);
  return engine::reportValidation(context, std::cout);
}

}  // namespace sky_scene
