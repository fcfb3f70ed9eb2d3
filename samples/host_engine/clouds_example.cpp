#include <cstdio>
#include <memory>

#include <vkclouds/vkclouds.h>

// Once, after creating the device with what vkclouds::Context::requirements() lists.
std::unique_ptr<vkclouds::Context> createClouds(const vkclouds::HostDevice& device) {
  vkclouds::ContextDesc desc;
  desc.device = device;     // the host's instance, devices, queue and what it enabled
  desc.framesInFlight = 2;  // record() command buffers that may be pending at once
  desc.quality = vkclouds::qualityPreset(vkclouds::QualityPreset::Medium);
  std::unique_ptr<vkclouds::Context> clouds;
  if (vkclouds::Error error = vkclouds::Context::create(desc, clouds)) {
    std::fprintf(stderr, "%s\n", error.message().c_str());  // names every missing feature
    return nullptr;
  }
  vkclouds::CloudDesc cumulus;  // a 64^3 cellular automaton; defaults for everything else
  cumulus.simulation.warmUpSteps = 60;  // formed on the first frame
  cumulus.placement.center = {0.0f, 1400.0f, -3000.0f};
  cumulus.placement.size = {2400.0f, 1600.0f, 2400.0f};
  vkclouds::CloudId id;
  if (vkclouds::Error error = clouds->addCloud(cumulus, id)) {
    std::fprintf(stderr, "%s\n", error.message().c_str());
    return nullptr;
  }
  return clouds;
}

// Every frame, on the render thread, outside any render pass: `targets` are the
// host's colour and depth images with the layouts they are in and must be left in.
bool drawClouds(vkclouds::Context& clouds, VkCommandBuffer cmd, double seconds, const vkclouds::View& view,
                const vkclouds::Targets& targets) {
  vkclouds::Error error = clouds.update(seconds);
  if (!error) error = clouds.record(cmd, view, targets);
  if (error) std::fprintf(stderr, "%s\n", error.message().c_str());
  return error.ok();
}
