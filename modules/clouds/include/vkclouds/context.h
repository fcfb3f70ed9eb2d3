#pragma once
// vkclouds: the clouds module on the host's own Vulkan device.
//
//   vkclouds::ContextDesc desc;
//   desc.device = {instance, physicalDevice, device, queueFamily, queue, vkGetInstanceProcAddr};
//   std::unique_ptr<vkclouds::Context> clouds;
//   if (vkclouds::Error e = vkclouds::Context::create(desc, clouds)) log(e.message());
//   vkclouds::CloudId cumulus;
//   clouds->addCloud(vkclouds::CloudDesc{}, cumulus);
//   ... each frame, on the render thread:
//   clouds->update(seconds);
//   clouds->record(commandBuffer, view, targets);
//
// The contract (inputs, barriers, frames in flight, threading, memory) is in
// docs/integration.md.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vkclouds/cloud.h"
#include "vkclouds/error.h"
#include "vkclouds/export.h"
#include "vkclouds/frame.h"

namespace vkclouds {

enum class Severity { Info, Warning, Error };
using MessageCallback = void (*)(void* user, Severity severity, const char* message);

// The host's Vulkan objects; the module creates no instance, device, window
// or swapchain. The device must have been created with what the module needs
// (Context::requirements lists it) and the host says what it enabled.
struct HostDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;  // graphics and compute
  VkQueue queue = VK_NULL_HANDLE;  // the queue the host submits the module's commands to
  // Every Vulkan command the module calls is loaded through it (and the vkGetDeviceProcAddr it returns).
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
  uint32_t apiVersion = VK_API_VERSION_1_3;  // the version the instance was created for
  // The pNext chain of VkDeviceCreateInfo as the host passed it (the features it enabled).
  const void* enabledFeatures = nullptr;
  std::vector<const char*> enabledExtensions;  // device extensions the host enabled
  // Optional: passed to every vkCreate*, vkDestroy* and vkAllocateMemory the module calls (must outlive the context).
  const VkAllocationCallbacks* allocator = nullptr;
  // The instance has VK_EXT_debug_utils enabled: the module names its objects and labels its passes for debuggers.
  bool debugUtilsEnabled = false;
};

struct ContextDesc {
  HostDevice device;
  uint32_t framesInFlight = 2;  // command buffers of record() that may be pending at once
  Quality quality;
  MessageCallback onMessage = nullptr;  // optional: warnings and errors, also returned as values
  void* messageUser = nullptr;
};

struct CloudId {
  uint64_t value = 0;  // 0 is never a cloud
};

struct MemoryReport {
  uint64_t deviceBytes = 0;  // device memory the module holds now
  uint32_t allocations = 0;
};

// GPU time of one kind of pass in a frame ("ca step", "light sweep",
// "clouds", ...): the sum over the `count` passes of that kind (one per cloud
// for per-cloud passes).
struct PassTime {
  std::string name;
  double milliseconds = 0.0;
  uint32_t count = 0;
};

// What one record() did: the clouds the view needed and the work they ran.
struct FrameStats {
  uint32_t clouds = 0;        // in the context
  uint32_t culled = 0;        // outside the view or beyond Quality::maxDistance: nothing recorded for them
  uint32_t caSteps = 0;       // CA steps recorded, all clouds together
  uint32_t lightUpdates = 0;  // light volumes recomputed
  uint32_t shadowedLights = 0;  // of them, lit through the shadow of other clouds (Quality::interCloudShadows)
  uint32_t deferred = 0;      // clouds in view with due work left for a later frame by the update budget
  double estimatedUpdateMs = 0.0;  // the budget's cost model for the steps and light updates recorded
  uint32_t tinyClouds = 0;  // clouds marched together from their coarse copies (Quality::tinyCloudPixels)
};

// The clouds' shadow on the ground (Context::recordShadows): a sun-space map
// of the share of the sun's light that passes the clouds (1: no cloud).
struct ShadowMap {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;  // one channel (R16_SFLOAT): sample .r
  uint32_t size = 0;                      // texels a side
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  // SHADER_READ_ONLY_OPTIMAL once recorded
  VkPipelineStageFlags2 stages = 0;  // the shader reads it was made visible to: vertex and fragment shaders
  // Column-major: world (x, y, z, 1) to (u, v, 0, 1), u and v in [0, 1] across the map;
  // sample with a linear filter and a white border (outside the map: no shadow).
  float worldToMap[16] = {};
};

// One cloud's state (Context::cloudStatus).
struct CloudStatus {
  bool culled = false;        // in the last record(): outside the view or too far
  uint64_t steps = 0;         // CA steps its simulation ran (its warm-up included; an instance: its source's simulation's)
  uint64_t lightUpdates = 0;  // light volumes computed since it was added
  uint32_t framesWaited = 0;  // frames in a row the update budget deferred its due work
  double levelOfDetail = 1.0; // in the last frame it was in view: its share of the march's samples (Quality::lodPixelsPerCell)
  uint64_t lightCells = 0;    // of its light volume: half as fine on each axis below a level of detail of 0.45 (back above
                              // 0.55), where 8 cells a side remain
  uint32_t lightUpdateFrames = 1;  // the frames each update of its light is spread over (Quality::lightUpdateFrames)
};

class VKCLOUDS_API Context {
 public:
  // The versions, features and extensions the module needs, one per line.
  static std::vector<std::string> requirements();

  // Checks the host's device against requirements() and reports each thing it lacks by name.
  static Error create(const ContextDesc& desc, std::unique_ptr<Context>& context);
  // The host must have waited for every frame that recorded the module's
  // commands (e.g. vkDeviceWaitIdle) before destroying the context.
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Creates the cloud's resources; warm-up steps and static densities are
  // submitted to the host's queue and waited for here (not while the host uses that queue).
  Error addCloud(const CloudDesc& desc, CloudId& id);
  // Another cloud of `source`'s density at `placement` (scaled to its size):
  // the simulation steps once for all the clouds that share it, each has its
  // own light volume (and so its own drift, optics changes and culling). It
  // lives on when `source` is removed.
  Error addInstance(CloudId source, const Placement& placement, CloudId& id);
  // Replaces the whole description: the simulation starts again.
  Error updateCloud(CloudId id, const CloudDesc& desc);
  // Moves the cloud (it drifts on from the new centre); the simulation goes on.
  Error setPlacement(CloudId id, const Placement& placement);
  // Changes the simulation's rule, t_ext, probabilities, shape, wind, rate or dynamics (false: paused) and
  // goes on from its current state, for every cloud that shows it; the light is computed again. The grid,
  // seed, initial state, warm-up and density settings shape a simulation's start: changing one is an
  // error that says to use updateCloud. Reads the state back and waits for that (an edit, not a per-frame
  // call): call it between a frame's submit and the next record().
  Error setSimulation(CloudId id, const Simulation& simulation);
  // Runs `steps` (1 to 10000) CA steps of the cloud's simulation now, a paused one too, and waits for them.
  Error stepSimulation(CloudId id, uint32_t steps);
  // Changes the optics: the light is computed again, the simulation goes on.
  Error setOptics(CloudId id, const Optics& optics);
  // The cloud is destroyed once the framesInFlight record() calls after this one have been made.
  Error removeCloud(CloudId id);
  uint32_t cloudCount() const;

  // Applies at once; the light volumes are rebuilt when lightScale or
  // lightUpdateInterval change; densityRadius applies to clouds added later.
  Error setQuality(const Quality& quality);
  Quality quality() const;

  // The time of the frame about to be recorded, seconds on the host's clock (never decreasing).
  Error update(double seconds);
  // Records this frame's cloud work into `commandBuffer` (begun, outside any
  // render pass): simulation steps due, light updates, the ray march over
  // targets.color. Leaves every target in its layoutAfter. Submit it to the
  // queue of HostDevice, in the order of the record() calls.
  Error record(VkCommandBuffer commandBuffer, const View& view, const Targets& targets);
  // Optional, before the host's passes that light the ground and before
  // record(), in the same command buffer (a recordShadows not followed by a
  // record() ends its frame at the next recordShadows): draws the clouds' shadow map for
  // this frame (Quality::shadowMapSize and shadowDistance) from their current
  // light volumes and positions. The map belongs to the frame in flight; the
  // host samples it in vertex or fragment shaders until it submits the frame.
  Error recordShadows(VkCommandBuffer commandBuffer, const View& view, ShadowMap& map);

  MemoryReport memory() const;
  // GPU time of each of the module's passes in the last frame whose
  // timestamps are available (framesInFlight frames back); empty without timestamps.
  std::vector<PassTime> lastFrameTimes() const;
  // The last record()'s culling and scheduling.
  FrameStats lastFrameStats() const;
  Error cloudStatus(CloudId id, CloudStatus& status) const;
  // Tools: the cloud's light volume (x fastest) and its size; waits for the device to idle.
  Error readLightVolume(CloudId id, std::vector<float>& values, uint32_t size[3]);
  // Tools (a path-traced reference of the same clouds): the density the last frame marched (a simulation's two
  // states blended as the march blends them, or the static density; not turned or mirrored: placement says how it
  // is shown), x fastest, its grid, and the box it fills at the clock of the last update(); waits for the device to idle.
  Error readDensity(CloudId id, std::vector<float>& values, uint32_t size[3], Vec3& boxMin, Vec3& boxSize);
  // Tools: the last recorded shadow map (x fastest), once the frame that recorded it was submitted; waits for the device to idle.
  Error readShadowMap(std::vector<float>& values, uint32_t& size);

  struct Impl;

 private:
  explicit Context(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vkclouds
