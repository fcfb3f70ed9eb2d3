#include "engine/gpu/spirv_reflection.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace engine {
namespace {

// The SPIR-V enumerants used below (SPIR-V 1.6 specification, section 3).
enum Op : uint32_t {
  OpName = 5, OpEntryPoint = 15, OpExecutionMode = 16, OpTypeInt = 21, OpTypeFloat = 22, OpTypeVector = 23,
  OpTypeMatrix = 24, OpTypeImage = 25, OpTypeSampler = 26, OpTypeSampledImage = 27, OpTypeArray = 28,
  OpTypeRuntimeArray = 29, OpTypeStruct = 30, OpTypePointer = 32, OpConstant = 43, OpVariable = 59,
  OpDecorate = 71, OpMemberDecorate = 72, OpExecutionModeId = 331,
};
enum Decoration : uint32_t {
  SpecId = 1, BufferBlock = 3, ArrayStride = 6, MatrixStride = 7, Binding = 33, DescriptorSet = 34, Offset = 35,
};
enum StorageClass : uint32_t { UniformConstant = 0, Uniform = 2, PushConstant = 9, StorageBuffer = 12 };
constexpr uint32_t kExecutionModeLocalSize = 17;
constexpr uint32_t kExecutionModeLocalSizeId = 38;
constexpr uint32_t kMagic = 0x07230203;

struct Id {
  uint32_t opcode = 0;
  std::vector<uint32_t> operands;  // the instruction's words after the result id
  std::string name;
  std::vector<uint32_t> memberOffsets;
  uint32_t matrixStride = 0;       // for a struct, the stride of its matrix members
  uint32_t arrayStride = 0;
  uint32_t set = UINT32_MAX, binding = UINT32_MAX;
  bool bufferBlock = false;
  uint32_t constant = 0;
};

class Parser {
 public:
  Parser(std::span<const uint32_t> words, std::string_view shaderName) : words_(words), name_(shaderName) {}

  ShaderReflection run() {
    if (words_.size() < 5 || words_[0] != kMagic) fail("is not SPIR-V (bad magic number)");
    ids_.resize(words_[3]);
    for (size_t at = 5; at < words_.size();) {
      const uint32_t count = words_[at] >> 16;
      if (count == 0 || at + count > words_.size()) fail("has a truncated instruction");
      parseInstruction(words_[at] & 0xffffu, words_.subspan(at + 1, count - 1));
      at += count;
    }
    for (const Id& entry : ids_) collectVariable(entry);
    // LocalSizeId names constants that may be declared after the execution mode.
    if (localSizeIds_[0] != 0)
      for (int axis = 0; axis < 3; ++axis) result_.localSize[axis] = id(localSizeIds_[axis]).constant;
    std::sort(result_.specializationIds.begin(), result_.specializationIds.end());
    std::sort(result_.bindings.begin(), result_.bindings.end(),
              [](const ReflectedBinding& a, const ReflectedBinding& b) { return a.binding < b.binding; });
    return result_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("shader '" + std::string(name_) + "' " + what);
  }

  Id& id(uint32_t index) {
    if (index >= ids_.size()) fail("uses id " + std::to_string(index) + " beyond its bound");
    return ids_[index];
  }

  void parseInstruction(uint32_t opcode, std::span<const uint32_t> ops) {
    switch (opcode) {
      case OpEntryPoint:
        result_.stage = stageOf(ops[0]);
        break;
      case OpExecutionMode:
        if (ops[1] == kExecutionModeLocalSize) result_.localSize = {ops[2], ops[3], ops[4]};
        break;
      case OpExecutionModeId:
        if (ops[1] == kExecutionModeLocalSizeId) localSizeIds_ = {ops[2], ops[3], ops[4]};
        break;
      case OpName:
        id(ops[0]).name = reinterpret_cast<const char*>(ops.data() + 1);
        break;
      case OpDecorate:
        decorate(id(ops[0]), ops[1], ops.size() > 2 ? ops[2] : 0);
        break;
      case OpMemberDecorate:
        if (ops[2] == Offset) {
          Id& target = id(ops[0]);
          if (target.memberOffsets.size() <= ops[1]) target.memberOffsets.resize(ops[1] + 1, 0);
          target.memberOffsets[ops[1]] = ops[3];
        } else if (ops[2] == MatrixStride) {
          id(ops[0]).matrixStride = ops[3];
        }
        break;
      case OpConstant:
        id(ops[1]).opcode = OpConstant;
        id(ops[1]).constant = ops[2];
        break;
      case OpVariable:
        id(ops[1]).opcode = OpVariable;
        id(ops[1]).operands = {ops[0], ops[2]};  // pointer type, storage class
        break;
      case OpTypeInt: case OpTypeFloat: case OpTypeVector: case OpTypeMatrix: case OpTypeImage:
      case OpTypeSampler: case OpTypeSampledImage: case OpTypeArray: case OpTypeRuntimeArray:
      case OpTypeStruct: case OpTypePointer:
        id(ops[0]).opcode = opcode;
        id(ops[0]).operands.assign(ops.begin() + 1, ops.end());
        break;
      default:
        break;
    }
  }

  void decorate(Id& target, uint32_t decoration, uint32_t value) {
    switch (decoration) {
      case SpecId: result_.specializationIds.push_back(value); break;
      case BufferBlock: target.bufferBlock = true; break;
      case ArrayStride: target.arrayStride = value; break;
      case Binding: target.binding = value; break;
      case DescriptorSet: target.set = value; break;
      default: break;
    }
  }

  VkShaderStageFlagBits stageOf(uint32_t model) const {
    switch (model) {
      case 0: return VK_SHADER_STAGE_VERTEX_BIT;
      case 4: return VK_SHADER_STAGE_FRAGMENT_BIT;
      case 5: return VK_SHADER_STAGE_COMPUTE_BIT;
      default: fail("has an execution model (" + std::to_string(model) + ") vkclouds does not use");
    }
  }

  // Size in bytes of a type inside an explicitly laid out block.
  uint32_t sizeOf(uint32_t typeId, uint32_t matrixStride) {
    const Id& type = id(typeId);
    switch (type.opcode) {
      case OpTypeInt: case OpTypeFloat: return type.operands[0] / 8;
      case OpTypeVector: return type.operands[1] * sizeOf(type.operands[0], 0);
      case OpTypeMatrix: return type.operands[1] * (matrixStride ? matrixStride : sizeOf(type.operands[0], 0));
      case OpTypeArray: return id(type.operands[1]).constant * type.arrayStride;
      case OpTypeStruct: {
        uint32_t size = 0;
        for (size_t m = 0; m < type.operands.size(); ++m) {
          const uint32_t offset = m < type.memberOffsets.size() ? type.memberOffsets[m] : 0;
          size = std::max(size, offset + sizeOf(type.operands[m], type.matrixStride));
        }
        return size;
      }
      default: fail("has a push-constant member type (opcode " + std::to_string(type.opcode) + ") of unknown size");
    }
  }

  VkDescriptorType descriptorTypeOf(const Id& pointee, uint32_t storageClass) {
    if (storageClass == StorageBuffer) return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    if (storageClass == Uniform) return pointee.bufferBlock ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    // OpTypeImage operands: sampled type, Dim, depth, arrayed, MS, Sampled (1: with a sampler, 2: storage), format.
    constexpr uint32_t kDimBuffer = 5;
    switch (pointee.opcode) {
      case OpTypeSampledImage: {
        const Id& image = id(pointee.operands[0]);
        return image.operands[1] == kDimBuffer ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER
                                               : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      }
      case OpTypeSampler: return VK_DESCRIPTOR_TYPE_SAMPLER;
      case OpTypeImage:
        if (pointee.operands[1] == kDimBuffer)
          return pointee.operands[5] == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
        return pointee.operands[5] == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
      default: fail("has a resource variable of a kind this parser does not know (opcode " + std::to_string(pointee.opcode) + ")");
    }
  }

  void collectVariable(const Id& variable) {
    if (variable.opcode != OpVariable) return;
    const uint32_t storageClass = variable.operands[1];
    const Id& pointer = id(variable.operands[0]);
    uint32_t pointeeId = pointer.operands[1];
    if (storageClass == PushConstant) {
      result_.pushConstantSize = sizeOf(pointeeId, 0);
      return;
    }
    if (storageClass != UniformConstant && storageClass != Uniform && storageClass != StorageBuffer) return;
    uint32_t count = 1;
    if (id(pointeeId).opcode == OpTypeArray) {
      count = id(id(pointeeId).operands[1]).constant;
      pointeeId = id(pointeeId).operands[0];
    }
    const Id& pointee = id(pointeeId);
    ReflectedBinding binding;
    binding.set = variable.set;
    binding.binding = variable.binding;
    binding.type = descriptorTypeOf(pointee, storageClass);
    binding.count = count;
    binding.name = !variable.name.empty() ? variable.name : pointee.name;
    if (binding.set == UINT32_MAX || binding.binding == UINT32_MAX)
      fail("has resource '" + binding.name + "' without set and binding decorations");
    result_.bindings.push_back(binding);
  }

  std::span<const uint32_t> words_;
  std::string_view name_;
  std::vector<Id> ids_;
  std::array<uint32_t, 3> localSizeIds_{0, 0, 0};
  ShaderReflection result_;
};

}  // namespace

ShaderReflection reflectSpirv(std::span<const uint32_t> words, std::string_view shaderName) {
  return Parser(words, shaderName).run();
}

}  // namespace engine
