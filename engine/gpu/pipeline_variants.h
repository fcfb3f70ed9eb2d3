#pragma once
// Pipelines of one shader that differ only in their specialization
// constants, each created the first time it is asked for: a module keeps
// per-object constants (a cloud's rule, its octave count) in the shader
// without building every combination up front.
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/gpu/pipeline.h"

namespace engine {

template <typename Desc>  // ComputePipelineDesc or GraphicsPipelineDesc
class PipelineVariants {
 public:
  // `base` without constants; its name gets the constants appended. Its
  // SPIR-V is copied: pipelines are created later, when the caller's words
  // may be gone.
  PipelineVariants(GpuContext& context, Desc base) : context_(context), base_(std::move(base)) { keepCode(base_); }
  // base_'s spans point into code_: a copy would share the original's words.
  // A move keeps them (a vector's move keeps its storage); a moved-from object must not create pipelines.
  PipelineVariants(const PipelineVariants&) = delete;
  PipelineVariants& operator=(const PipelineVariants&) = delete;
  PipelineVariants(PipelineVariants&&) noexcept = default;

  const Pipeline& get(const std::vector<uint32_t>& constants) const {
    auto found = variants_.find(constants);
    if (found != variants_.end()) return found->second;
    Desc desc = base_;
    desc.constants = constants;
    std::string values;
    for (uint32_t c : constants) values += (values.empty() ? "" : ", ") + std::to_string(c);
    desc.name += " (" + values + ")";
    return variants_.emplace(constants, create(desc)).first->second;
  }

 private:
  void keepCode(ComputePipelineDesc& desc) { desc.spirv = keep(0, desc.spirv); }
  void keepCode(GraphicsPipelineDesc& desc) {
    desc.vertexSpirv = keep(0, desc.vertexSpirv);
    desc.fragmentSpirv = keep(1, desc.fragmentSpirv);
  }
  std::span<const uint32_t> keep(std::size_t slot, std::span<const uint32_t> words) {
    code_[slot].assign(words.begin(), words.end());
    return code_[slot];
  }
  Pipeline create(const ComputePipelineDesc& desc) const { return createComputePipeline(context_, desc); }
  Pipeline create(const GraphicsPipelineDesc& desc) const { return createGraphicsPipeline(context_, desc); }

  GpuContext& context_;
  std::vector<uint32_t> code_[2];  // the SPIR-V base_'s spans point at
  Desc base_;
  mutable std::map<std::vector<uint32_t>, Pipeline> variants_;  // a cache: creating one changes no observable state
};

}  // namespace engine
