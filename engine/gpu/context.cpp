#include "engine/gpu/context.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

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
  ownedInstance_ = std::make_unique<Instance>(instanceOptions);
  if (options.createSurface) surface_ = options.createSurface(ownedInstance_->get());

  DeviceOptions deviceOptions;
  deviceOptions.preferredName = options.deviceName;
  deviceOptions.surface = surface_;
  ownedDevice_ = std::make_unique<Device>(*ownedInstance_, deviceOptions);
  instance_ = ownedInstance_->get();
  physical_ = ownedDevice_->physical();
  device_ = ownedDevice_->get();
  queue_ = ownedDevice_->queue();
  queueFamily_ = ownedDevice_->queueFamily();
  timestampValidBits_ = ownedDevice_->timestampValidBits();
  functions_ = ownedDevice_->functions();
  validationLog_ = ownedInstance_->sharedValidationLog();
  finishSetup();
}

GpuContext::GpuContext(const BorrowedDevice& borrowed)
    : instance_(borrowed.instance),
      physical_(borrowed.physicalDevice),
      device_(borrowed.device),
      queue_(borrowed.queue),
      queueFamily_(borrowed.queueFamily),
      allocator_(borrowed.allocator),
      validationLog_(std::make_shared<ValidationLog>()) {
  uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
  if (queueFamily_ >= familyCount)
    throw std::invalid_argument("queue family " + std::to_string(queueFamily_) + " does not exist (the device has " +
                                std::to_string(familyCount) + ")");
  timestampValidBits_ = families[queueFamily_].timestampValidBits;
  functions_ = loadDeviceFunctions(borrowed.getInstanceProcAddr, instance_, device_, borrowed.debugUtils);
  if (!borrowed.pushDescriptors) functions_.cmdPushDescriptorSet = nullptr;  // not enabled: not to be called
  finishSetup();
}

void GpuContext::finishSetup() {
  vkGetPhysicalDeviceProperties(physical_, &properties_);
  memory_ = std::make_unique<MemoryAllocator>(physical_, device_, allocator_);
  descriptorArena_ = std::make_unique<DescriptorArena>(device_, allocator_);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueFamily_;
  VkCommandPool pool;
  VK_CHECK(vkCreateCommandPool(device(), &poolInfo, allocator_, &pool));
  commandPool_ = DeviceHandle<VkCommandPool>(device(), pool, vkDestroyCommandPool, allocator_);

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  VK_CHECK(vkCreateFence(device(), &fenceInfo, allocator_, &fence));
  immediateFence_ = DeviceHandle<VkFence>(device(), fence, vkDestroyFence, allocator_);
}

GpuContext::~GpuContext() {
  // A borrowed device's frames are the host's to wait for (it destroys the module first).
  if (ownedDevice_) vkDeviceWaitIdle(device());
  immediateFence_.reset();
  commandPool_.reset();
  descriptorArena_.reset();
  memory_.reset();
  ownedDevice_.reset();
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

  // Descriptor sets (without push descriptors) of this submission only, freed once it is waited for.
  struct ImmediateSets {
    DescriptorArena& arena;
    uint32_t previous;
    ~ImmediateSets() { arena.select(previous); }
  } immediateSets{*descriptorArena_, descriptorArena_->selected()};
  descriptorArena_->reset(DescriptorArena::kImmediateSlot);
  descriptorArena_->select(DescriptorArena::kImmediateSlot);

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
