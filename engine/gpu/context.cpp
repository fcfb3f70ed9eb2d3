#include "engine/gpu/context.h"

#include <cstdlib>
#include <cstring>

#include "engine/gpu/vk_check.h"

namespace engine {

bool validationRequestedByEnvironment() {
  if (const char* env = std::getenv("VKCLOUDS_VALIDATION")) return std::strcmp(env, "0") != 0;
#ifdef NDEBUG
  return false;
#else
  return true;
#endif
}

GpuContext::GpuContext(const GpuContextOptions& options) {
  InstanceOptions instanceOptions;
  instanceOptions.validation = options.validation;
  instanceOptions.extensions = options.instanceExtensions;
  instanceOptions.log = options.validationLog;
  instance_ = std::make_unique<Instance>(instanceOptions);
  if (options.createSurface) surface_ = options.createSurface(instance_->get());

  DeviceOptions deviceOptions;
  deviceOptions.preferredName = options.deviceName;
  deviceOptions.surface = surface_;
  device_ = std::make_unique<Device>(*instance_, deviceOptions);
  memory_ = std::make_unique<MemoryAllocator>(device_->physical(), device_->get());

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = device_->queueFamily();
  VkCommandPool pool;
  VK_CHECK(vkCreateCommandPool(device(), &poolInfo, nullptr, &pool));
  commandPool_ = DeviceHandle<VkCommandPool>(device(), pool, vkDestroyCommandPool);

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  VK_CHECK(vkCreateFence(device(), &fenceInfo, nullptr, &fence));
  immediateFence_ = DeviceHandle<VkFence>(device(), fence, vkDestroyFence);
}

GpuContext::~GpuContext() {
  if (device_) vkDeviceWaitIdle(device());
  immediateFence_.reset();
  commandPool_.reset();
  memory_.reset();
  device_.reset();
  if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance(), surface_, nullptr);
}

void GpuContext::setDebugName(VkObjectType type, uint64_t handle, std::string_view name) const {
  if (!functions().setDebugUtilsObjectName || handle == 0) return;
  const std::string text(name);
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = text.c_str();
  VK_CHECK(functions().setDebugUtilsObjectName(device(), &info));
}

void GpuContext::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocateInfo.commandPool = commandPool_.get();
  allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocateInfo.commandBufferCount = 1;
  VkCommandBuffer cmd;
  VK_CHECK(vkAllocateCommandBuffers(device(), &allocateInfo, &cmd));
  struct FreeOnExit {
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer cmd;
    ~FreeOnExit() { vkFreeCommandBuffers(device, pool, 1, &cmd); }
  } freeOnExit{device(), commandPool_.get(), cmd};

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));

  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  const VkFence fence = immediateFence_.get();
  VK_CHECK(vkQueueSubmit2(queue(), 1, &submit, fence));
  VK_CHECK(vkWaitForFences(device(), 1, &fence, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device(), 1, &fence));
}

ScopedLabel::ScopedLabel(const GpuContext& context, VkCommandBuffer cmd, std::string_view name)
    : context_(context), cmd_(cmd) {
  if (!context_.functions().cmdBeginDebugUtilsLabel) return;
  const std::string text(name);
  VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  label.pLabelName = text.c_str();
  context_.functions().cmdBeginDebugUtilsLabel(cmd_, &label);
}

ScopedLabel::~ScopedLabel() {
  if (context_.functions().cmdEndDebugUtilsLabel) context_.functions().cmdEndDebugUtilsLabel(cmd_);
}

}  // namespace engine
