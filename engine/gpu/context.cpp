#include "engine/gpu/context.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gpu/vk_check.h"

namespace engine {

GpuContext::GpuContext(const BorrowedDevice& borrowed)
    : instance_(borrowed.instance),
      physical_(borrowed.physicalDevice),
      device_(borrowed.device),
      queue_(borrowed.queue),
      queueFamily_(borrowed.queueFamily),
      allocator_(borrowed.allocator),
      vk_(VulkanFunctions::forDevice(borrowed.getInstanceProcAddr, borrowed.instance, borrowed.device)),
      validationLog_(std::make_shared<ValidationLog>()) {
  uint32_t familyCount = 0;
  vk_.GetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vk_.GetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
  if (queueFamily_ >= familyCount)
    throw std::invalid_argument("queue family " + std::to_string(queueFamily_) + " does not exist (the device has " +
                                std::to_string(familyCount) + ")");
  timestampValidBits_ = families[queueFamily_].timestampValidBits;
  functions_ = loadDeviceFunctions(borrowed.getInstanceProcAddr, instance_, device_, borrowed.pushDescriptors,
                                   borrowed.debugUtils);
  finishSetup();
}

void GpuContext::finishSetup() {
  vk_.GetPhysicalDeviceProperties(physical_, &properties_);
  memory_ = std::make_unique<MemoryAllocator>(vk_, physical_, device_, allocator_);
  descriptorArena_ = std::make_unique<DescriptorArena>(vk_, device_, allocator_);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueFamily_;
  VkCommandPool pool;
  VK_CHECK(vk_.CreateCommandPool(device(), &poolInfo, allocator_, &pool));
  commandPool_ = DeviceHandle<VkCommandPool>(device(), pool, vk_.DestroyCommandPool, allocator_);

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  VK_CHECK(vk_.CreateFence(device(), &fenceInfo, allocator_, &fence));
  immediateFence_ = DeviceHandle<VkFence>(device(), fence, vk_.DestroyFence, allocator_);
}

GpuContext::~GpuContext() {
  // A borrowed device's frames are the host's to wait for (it destroys the module first).
  if (ownedDevice_) vk_.DeviceWaitIdle(device());
  immediateFence_.reset();
  commandPool_.reset();
  descriptorArena_.reset();
  memory_.reset();
  owned_.reset();  // the device, surface and instance this context made, in that order
}

const VkFormatProperties& GpuContext::formatProperties(VkFormat format) const {
  auto found = formatProperties_.find(format);
  if (found == formatProperties_.end()) {
    VkFormatProperties properties;
    vk_.GetPhysicalDeviceFormatProperties(physical_, format, &properties);
    found = formatProperties_.emplace(format, properties).first;
  }
  return found->second;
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
  VK_CHECK(vk_.AllocateCommandBuffers(device(), &allocateInfo, &cmd));
  struct FreeOnExit {
    const VulkanFunctions& vk;
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer cmd;
    ~FreeOnExit() { vk.FreeCommandBuffers(device, pool, 1, &cmd); }
  } freeOnExit{vk_, device(), commandPool_.get(), cmd};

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
  VK_CHECK(vk_.BeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vk_.EndCommandBuffer(cmd));

  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  const VkFence fence = immediateFence_.get();
  VK_CHECK(vk_.QueueSubmit2(queue(), 1, &submit, fence));
  VK_CHECK(vk_.WaitForFences(device(), 1, &fence, VK_TRUE, UINT64_MAX));
  VK_CHECK(vk_.ResetFences(device(), 1, &fence));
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
