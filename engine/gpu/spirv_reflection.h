#pragma once
// Just enough SPIR-V parsing to check a shader against the C++ that drives
// it: the stage, the workgroup size, the push-constant block size, the
// specialization constants and the descriptor bindings (from which pipeline
// layouts are built).
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace engine {

struct ReflectedBinding {
  uint32_t set = 0;
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_MAX_ENUM;
  uint32_t count = 1;
  std::string name;  // the GLSL variable or block name, for error messages
};

struct ShaderReflection {
  VkShaderStageFlagBits stage = VK_SHADER_STAGE_ALL;
  std::array<uint32_t, 3> localSize{0, 0, 0};  // compute only
  uint32_t pushConstantSize = 0;               // bytes; 0 without a push-constant block
  std::vector<uint32_t> specializationIds;     // constant_id of each specialization constant, ascending
  std::vector<ReflectedBinding> bindings;
};

// Throws std::runtime_error naming `shaderName` when the words are not SPIR-V
// or use something this parser does not understand.
ShaderReflection reflectSpirv(std::span<const uint32_t> words, std::string_view shaderName);

}  // namespace engine
