// The context that creates its own instance and device through the Vulkan
// loader (the engine's samples, tools and tests). Kept apart from context.cpp
// so that code borrowing a host's device (the clouds module's shared library)
// links none of this, and so no loader.
#include <cstdlib>
#include <cstring>
#include <ostream>

#include "engine/gpu/context.h"

namespace engine {
namespace {

// Destroyed in reverse: device, then surface, then instance.
struct OwnedObjects {
  std::unique_ptr<Instance> instance;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  std::unique_ptr<Device> device;
  ~OwnedObjects() {
    device.reset();
    if (surface != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance->get(), surface, nullptr);
  }
};

}  // namespace

int reportValidation(GpuContext& context, std::ostream& out) {
  if (!context.validationEnabled()) return 0;
  const ValidationLog& log = context.validationLog();
  out << "validation: " << log.errorCount() << " error(s), " << log.warningCount() << " warning(s)\n";
  return log.messageCount() == 0 ? 0 : 1;
}

bool validationRequestedByEnvironment() {
  if (const char* env = std::getenv("VKCLOUDS_VALIDATION")) return std::strcmp(env, "0") != 0;
#ifdef NDEBUG
  return false;
#else
  return true;
#endif
}

GpuContext::GpuContext(const GpuContextOptions& options) {
  auto owned = std::make_shared<OwnedObjects>();
  owned_ = owned;
  InstanceOptions instanceOptions;
  instanceOptions.validation = options.validation;
  instanceOptions.extensions = options.instanceExtensions;
  instanceOptions.log = options.validationLog;
  owned->instance = std::make_unique<Instance>(instanceOptions);
  if (options.createSurface) owned->surface = options.createSurface(owned->instance->get());

  DeviceOptions deviceOptions;
  deviceOptions.preferredName = options.deviceName;
  deviceOptions.surface = owned->surface;
  owned->device = std::make_unique<Device>(*owned->instance, deviceOptions);
  ownedInstance_ = owned->instance.get();
  ownedDevice_ = owned->device.get();
  surface_ = owned->surface;
  instance_ = ownedInstance_->get();
  physical_ = ownedDevice_->physical();
  device_ = ownedDevice_->get();
  queue_ = ownedDevice_->queue();
  queueFamily_ = ownedDevice_->queueFamily();
  timestampValidBits_ = ownedDevice_->timestampValidBits();
  functions_ = ownedDevice_->functions();
  vk_ = VulkanFunctions::forDevice(vkGetInstanceProcAddr, instance_, device_);
  validationLog_ = ownedInstance_->sharedValidationLog();
  finishSetup();
}

}  // namespace engine
