#include "engine/gpu/pipeline.h"

#include <algorithm>
#include <numeric>

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"

namespace engine {

Pipeline::Pipeline(GpuContext& context, std::string name, VkPipelineBindPoint bindPoint)
    : context_(&context), vk_(&context.vk()), name_(std::move(name)), bindPoint_(bindPoint) {}
namespace {

std::string sizeText(const std::array<uint32_t, 3>& size) {
  return std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" + std::to_string(size[2]);
}

}  // namespace

DeviceHandle<VkShaderModule> createShaderModule(GpuContext& context, std::span<const uint32_t> spirv,
                                                const std::string& name) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module;
  VK_CHECK(context.vk().CreateShaderModule(context.device(), &info, context.allocator(), &module));
  context.setDebugName(module, VK_OBJECT_TYPE_SHADER_MODULE, name);
  return {context.device(), module, context.vk().DestroyShaderModule, context.allocator()};
}

ShaderReflection reflectStage(std::span<const uint32_t> spirv, const std::string& pipelineName,
                              VkShaderStageFlagBits expected) {
  ShaderReflection reflection = reflectSpirv(spirv, pipelineName);
  if (reflection.stage != expected)
    throw std::logic_error("pipeline '" + pipelineName + "': a shader of the wrong stage was given");
  return reflection;
}

void Pipeline::buildLayout(GpuContext& context, std::span<const ShaderReflection> stages, uint32_t expectedPushSize) {
  std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
  for (const ShaderReflection& stage : stages) {
    if (stage.pushConstantSize != 0) {
      if (pushConstantSize_ != 0 && pushConstantSize_ != stage.pushConstantSize)
        throw std::logic_error("pipeline '" + name_ + "': stages disagree on the push-constant size");
      pushConstantSize_ = stage.pushConstantSize;
      pushStages_ |= stage.stage;
    }
    for (const ReflectedBinding& binding : stage.bindings) {
      if (binding.set != 0)
        throw std::logic_error("pipeline '" + name_ + "': '" + binding.name + "' is in descriptor set " +
                               std::to_string(binding.set) + "; vkclouds pushes set 0 only");
      auto existing = std::find_if(bindings_.begin(), bindings_.end(),
                                   [&](const ReflectedBinding& b) { return b.binding == binding.binding; });
      if (existing != bindings_.end()) {
        if (existing->type != binding.type || existing->count != binding.count)
          throw std::logic_error("pipeline '" + name_ + "': binding " + std::to_string(binding.binding) +
                                 " has different types in different stages");
        layoutBindings[static_cast<size_t>(existing - bindings_.begin())].stageFlags |= stage.stage;
        continue;
      }
      bindings_.push_back(binding);
      layoutBindings.push_back(
          {binding.binding, binding.type, binding.count, static_cast<VkShaderStageFlags>(stage.stage), nullptr});
    }
  }
  if (pushConstantSize_ != expectedPushSize)
    throw std::logic_error("pipeline '" + name_ + "': the shaders declare " + std::to_string(pushConstantSize_) +
                           " bytes of push constants but the C++ side passes " + std::to_string(expectedPushSize));
  if (pushConstantSize_ > context.limits().maxPushConstantsSize)
    throw std::runtime_error("pipeline '" + name_ + "': " + std::to_string(pushConstantSize_) +
                             " bytes of push constants exceed the device limit of " +
                             std::to_string(context.limits().maxPushConstantsSize));

  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  if (context.pushDescriptors()) setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  setInfo.bindingCount = static_cast<uint32_t>(layoutBindings.size());
  setInfo.pBindings = layoutBindings.data();
  VkDescriptorSetLayout set;
  VK_CHECK(context.vk().CreateDescriptorSetLayout(context.device(), &setInfo, context.allocator(), &set));
  setLayout_ = DeviceHandle<VkDescriptorSetLayout>(context.device(), set, context.vk().DestroyDescriptorSetLayout, context.allocator());

  const VkPushConstantRange range{pushStages_, 0, pushConstantSize_};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &set;
  layoutInfo.pushConstantRangeCount = pushConstantSize_ ? 1 : 0;
  layoutInfo.pPushConstantRanges = &range;
  VkPipelineLayout pipelineLayout;
  VK_CHECK(context.vk().CreatePipelineLayout(context.device(), &layoutInfo, context.allocator(), &pipelineLayout));
  layout_ = DeviceHandle<VkPipelineLayout>(context.device(), pipelineLayout, context.vk().DestroyPipelineLayout, context.allocator());
  context.setDebugName(pipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT, name_);
}

void Pipeline::dispatch(VkCommandBuffer cmd, uint32_t threadsX, uint32_t threadsY, uint32_t threadsZ) const {
  if (bindPoint_ != VK_PIPELINE_BIND_POINT_COMPUTE)
    throw std::logic_error("pipeline '" + name_ + "' is not a compute pipeline");
  auto groups = [](uint32_t threads, uint32_t size) { return (threads + size - 1) / size; };
  context_->vk().CmdDispatch(cmd, groups(threadsX, localSize_[0]), groups(threadsY, localSize_[1]), groups(threadsZ, localSize_[2]));
}

Specialization::Specialization(const ShaderReflection& stage, std::span<const uint32_t> values,
                               const std::string& pipelineName)
    : values_(values.begin(), values.end()) {
  std::vector<uint32_t> expectedIds(values.size());
  std::iota(expectedIds.begin(), expectedIds.end(), 0u);
  if (stage.specializationIds != expectedIds) {
    std::string ids;
    for (uint32_t id : stage.specializationIds) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    throw std::logic_error("pipeline '" + pipelineName + "': the shader's specialization constants have ids {" + ids +
                           "} but " + std::to_string(values.size()) + " values were given (for ids 0, 1, ...)");
  }
  for (uint32_t i = 0; i < values_.size(); ++i)
    entries_.push_back({i, i * static_cast<uint32_t>(sizeof(uint32_t)), sizeof(uint32_t)});
  info_ = {static_cast<uint32_t>(entries_.size()), entries_.data(), values_.size() * sizeof(uint32_t), values_.data()};
}

Pipeline createComputePipeline(GpuContext& context, const ComputePipelineDesc& desc) {
  const ShaderReflection reflection = reflectStage(desc.spirv, desc.name, VK_SHADER_STAGE_COMPUTE_BIT);
  if (reflection.localSize != desc.localSize)
    throw std::logic_error("pipeline '" + desc.name + "': the shader's workgroup is " +
                           sizeText(reflection.localSize) + " but the C++ side dispatches for " +
                           sizeText(desc.localSize));
  Pipeline pipeline(context, desc.name, VK_PIPELINE_BIND_POINT_COMPUTE);
  pipeline.localSize_ = reflection.localSize;
  pipeline.buildLayout(context, std::span(&reflection, 1), desc.pushConstantSize);

  DeviceHandle<VkShaderModule> module = createShaderModule(context, desc.spirv, desc.name);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module.get();
  info.stage.pName = "main";
  const Specialization specialization(reflection, desc.constants, desc.name);
  info.stage.pSpecializationInfo = specialization.info();
  info.layout = pipeline.layout_.get();
  VkPipeline handle;
  VK_CHECK(context.vk().CreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, context.allocator(), &handle));
  pipeline.pipeline_ = DeviceHandle<VkPipeline>(context.device(), handle, context.vk().DestroyPipeline, context.allocator());
  context.setDebugName(handle, VK_OBJECT_TYPE_PIPELINE, desc.name);
  return pipeline;
}

}  // namespace engine
