#include "engine/gpu/descriptors.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/gpu/context.h"
#include "engine/gpu/pipeline.h"

namespace engine {

VkWriteDescriptorSet& DescriptorWriter::add(uint32_t binding) {
  const auto& bindings = pipeline_.bindings();
  auto found = std::find_if(bindings.begin(), bindings.end(), [&](const ReflectedBinding& b) { return b.binding == binding; });
  if (found == bindings.end())
    throw std::logic_error("pipeline '" + pipeline_.name() + "' has no binding " + std::to_string(binding));
  for (const VkWriteDescriptorSet& write : writes_)
    if (write.dstBinding == binding)
      throw std::logic_error("pipeline '" + pipeline_.name() + "': binding " + std::to_string(binding) +
                             " ('" + found->name + "') written twice");
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = found->type;
  return writes_.emplace_back(write);
}

DescriptorWriter& DescriptorWriter::buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
  VkWriteDescriptorSet& write = add(binding);
  if (write.descriptorType != VK_DESCRIPTOR_TYPE_STORAGE_BUFFER && write.descriptorType != VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)
    throw std::logic_error("pipeline '" + pipeline_.name() + "': binding " + std::to_string(binding) +
                           " is not a buffer");
  write.pBufferInfo = &bufferInfos_.emplace_back(VkDescriptorBufferInfo{buffer, offset, range});
  return *this;
}

DescriptorWriter& DescriptorWriter::image(uint32_t binding, VkImageView view, VkSampler sampler) {
  VkWriteDescriptorSet& write = add(binding);
  VkImageLayout layout;
  switch (write.descriptorType) {
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
      layout = VK_IMAGE_LAYOUT_GENERAL;
      break;
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
      if (sampler == VK_NULL_HANDLE)
        throw std::logic_error("pipeline '" + pipeline_.name() + "': binding " + std::to_string(binding) +
                               " needs a sampler");
      [[fallthrough]];
    case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE:
      layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
      break;
    default:
      throw std::logic_error("pipeline '" + pipeline_.name() + "': binding " + std::to_string(binding) +
                             " is not an image");
  }
  write.pImageInfo = &imageInfos_.emplace_back(VkDescriptorImageInfo{sampler, view, layout});
  return *this;
}

DescriptorWriter& DescriptorWriter::texelBuffer(uint32_t binding, VkBufferView view) {
  VkWriteDescriptorSet& write = add(binding);
  if (write.descriptorType != VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER &&
      write.descriptorType != VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER)
    throw std::logic_error("pipeline '" + pipeline_.name() + "': binding " + std::to_string(binding) +
                           " is not a texel buffer");
  if (view == VK_NULL_HANDLE)
    throw std::logic_error("pipeline '" + pipeline_.name() + "': binding " + std::to_string(binding) +
                           " got a null buffer view");
  write.pTexelBufferView = &texelBufferViews_.emplace_back(view);
  return *this;
}

void DescriptorWriter::push(VkCommandBuffer cmd) const {
  for (const ReflectedBinding& binding : pipeline_.bindings()) {
    const bool written = std::any_of(writes_.begin(), writes_.end(),
                                     [&](const VkWriteDescriptorSet& w) { return w.dstBinding == binding.binding; });
    if (!written)
      throw std::logic_error("pipeline '" + pipeline_.name() + "': binding " + std::to_string(binding.binding) +
                             " ('" + binding.name + "') has no resource");
  }
  const GpuContext& context = pipeline_.context();
  if (context.pushDescriptors()) {
    context.functions().cmdPushDescriptorSet(cmd, pipeline_.bindPoint(), pipeline_.layout(), 0,
                                             static_cast<uint32_t>(writes_.size()), writes_.data());
    return;
  }
  // Without push descriptors: a set of the current frame slot, written and bound.
  const VkDescriptorSet set = context.descriptorArena().allocate(pipeline_.setLayout());
  std::vector<VkWriteDescriptorSet> writes = writes_;
  for (VkWriteDescriptorSet& write : writes) write.dstSet = set;
  context.vk().UpdateDescriptorSets(context.device(), static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  context.vk().CmdBindDescriptorSets(cmd, pipeline_.bindPoint(), pipeline_.layout(), 0, 1, &set, 0, nullptr);
}

}  // namespace engine
