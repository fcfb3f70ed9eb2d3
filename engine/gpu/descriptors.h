#pragma once
// Descriptors for one pipeline: name each binding's resource, then push.
// The descriptor type of each binding comes from the pipeline's reflection;
// pushing checks that every binding the shaders use got a resource. Pushed
// with VK_KHR_push_descriptor where the device has it, else written into a
// set of the context's DescriptorArena and bound.
#include <vulkan/vulkan.h>

#include <list>
#include <vector>

namespace engine {

class Pipeline;

class DescriptorWriter {
 public:
  explicit DescriptorWriter(const Pipeline& pipeline) : pipeline_(pipeline) {}

  DescriptorWriter& buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0,
                           VkDeviceSize range = VK_WHOLE_SIZE);
  // Storage images are bound in GENERAL, sampled ones in SHADER_READ_ONLY_OPTIMAL,
  // matching the render graph's layouts for those accesses.
  DescriptorWriter& image(uint32_t binding, VkImageView view, VkSampler sampler = VK_NULL_HANDLE);
  // Uniform or storage texel buffers (engine/gpu/buffer_view.h).
  DescriptorWriter& texelBuffer(uint32_t binding, VkBufferView view);

  void push(VkCommandBuffer cmd) const;

 private:
  VkWriteDescriptorSet& add(uint32_t binding);

  const Pipeline& pipeline_;
  std::vector<VkWriteDescriptorSet> writes_;
  // Stable addresses for the infos the writes point at.
  std::list<VkDescriptorBufferInfo> bufferInfos_;
  std::list<VkDescriptorImageInfo> imageInfos_;
  std::list<VkBufferView> texelBufferViews_;
};

}  // namespace engine
