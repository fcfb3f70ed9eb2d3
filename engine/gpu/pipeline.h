#pragma once
// Compute and graphics pipelines built from embedded SPIR-V. The layout (one
// push-descriptor set + one push-constant range) comes from reflection, and
// the workgroup and push-constant sizes are checked against what the C++
// side passes, so a shader/host mismatch fails at creation, not as garbage.
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/gpu/device_handle.h"
#include "engine/gpu/spirv_reflection.h"
#include "engine/gpu/vulkan_functions.h"

namespace engine {

class GpuContext;
struct ComputePipelineDesc;
struct GraphicsPipelineDesc;

class Pipeline {
 public:
  Pipeline() = default;

  VkPipeline get() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout setLayout() const { return setLayout_.get(); }
  VkPipelineBindPoint bindPoint() const { return bindPoint_; }
  const std::string& name() const { return name_; }
  const std::vector<ReflectedBinding>& bindings() const { return bindings_; }
  const GpuContext& context() const { return *context_; }

  void bind(VkCommandBuffer cmd) const { vk_->CmdBindPipeline(cmd, bindPoint_, pipeline_.get()); }

  template <typename PushConstants>
  void push(VkCommandBuffer cmd, const PushConstants& constants) const {
    if (sizeof(PushConstants) != pushConstantSize_)
      throw std::logic_error("pipeline '" + name_ + "': pushing " + std::to_string(sizeof(PushConstants)) +
                             " bytes but the shaders declare " + std::to_string(pushConstantSize_));
    vk_->CmdPushConstants(cmd, layout_.get(), pushStages_, 0, sizeof(PushConstants), &constants);
  }

  // Dispatches enough workgroups to cover the given number of threads per axis.
  void dispatch(VkCommandBuffer cmd, uint32_t threadsX, uint32_t threadsY = 1, uint32_t threadsZ = 1) const;

 private:
  friend Pipeline createComputePipeline(GpuContext&, const ComputePipelineDesc&);
  friend Pipeline createGraphicsPipeline(GpuContext&, const GraphicsPipelineDesc&);

  Pipeline(GpuContext& context, std::string name, VkPipelineBindPoint bindPoint);
  // Merges the stages' bindings into one push-descriptor set layout, checks
  // the push-constant block against the C++ size and creates the layout.
  void buildLayout(GpuContext& context, std::span<const ShaderReflection> stages, uint32_t expectedPushSize);

  const GpuContext* context_ = nullptr;
  const VulkanFunctions* vk_ = nullptr;  // the context's, for the commands recorded inline
  std::string name_;
  VkPipelineBindPoint bindPoint_ = VK_PIPELINE_BIND_POINT_COMPUTE;
  std::vector<ReflectedBinding> bindings_;
  std::array<uint32_t, 3> localSize_{0, 0, 0};
  uint32_t pushConstantSize_ = 0;
  VkShaderStageFlags pushStages_ = 0;
  DeviceHandle<VkDescriptorSetLayout> setLayout_;
  DeviceHandle<VkPipelineLayout> layout_;
  DeviceHandle<VkPipeline> pipeline_;
};

struct ComputePipelineDesc {
  std::string name;
  std::span<const uint32_t> spirv;
  std::array<uint32_t, 3> localSize{1, 1, 1};  // what the C++ side dispatches for
  uint32_t pushConstantSize = 0;               // sizeof the push-constant struct, or 0
  // Specialization constants, 32 bits each: element i for constant_id i.
  // They must name exactly the shader's constants.
  std::vector<uint32_t> constants;
};

enum class BlendMode {
  Opaque,
  // dst.rgb = src.rgb + dst.rgb * src.a, dst.a = dst.a * src.a: src.rgb is
  // premultiplied, src.a the transmittance of what was drawn (clouds over the
  // scene); drawing back to front composites correctly.
  AddScaledByTransmittance,
};

struct VertexLayout {
  uint32_t stride = 0;  // 0: no vertex buffer (full-screen passes)
  std::vector<VkVertexInputAttributeDescription> attributes;
};

struct GraphicsPipelineDesc {
  std::string name;
  std::span<const uint32_t> vertexSpirv;
  std::span<const uint32_t> fragmentSpirv;
  uint32_t pushConstantSize = 0;
  VertexLayout vertexLayout;
  std::vector<VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  bool depthTest = false;
  bool depthWrite = false;
  VkCompareOp depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reversed Z
  BlendMode blend = BlendMode::Opaque;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  // The fragment shader's specialization constants, 32 bits each: element i
  // for constant_id i. They must name exactly the shader's constants.
  std::vector<uint32_t> constants;
};

Pipeline createComputePipeline(GpuContext& context, const ComputePipelineDesc& desc);
Pipeline createGraphicsPipeline(GpuContext& context, const GraphicsPipelineDesc& desc);

// A stage's specialization constants: `values[i]` for constant_id i, after
// checking (std::logic_error naming the pipeline) that the shader declares
// exactly ids 0 .. values.size() - 1.
class Specialization {
 public:
  Specialization(const ShaderReflection& stage, std::span<const uint32_t> values, const std::string& pipelineName);
  const VkSpecializationInfo* info() const { return entries_.empty() ? nullptr : &info_; }

 private:
  std::vector<VkSpecializationMapEntry> entries_;
  std::vector<uint32_t> values_;
  VkSpecializationInfo info_{};
};

// Building blocks shared by the two pipeline builders.
DeviceHandle<VkShaderModule> createShaderModule(GpuContext& context, std::span<const uint32_t> spirv,
                                                const std::string& name);
ShaderReflection reflectStage(std::span<const uint32_t> spirv, const std::string& pipelineName,
                              VkShaderStageFlagBits expected);

}  // namespace engine
