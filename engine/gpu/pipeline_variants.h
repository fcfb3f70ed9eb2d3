#pragma once
// Pipelines of one shader that differ only in their specialization
// constants, each created the first time it is asked for: a module keeps
// per-object constants (a cloud's rule, its octave count) in the shader
// without building every combination up front.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/gpu/pipeline.h"

namespace engine {

template <typename Desc>  // ComputePipelineDesc or GraphicsPipelineDesc
class PipelineVariants {
 public:
  // `base` without constants; its name gets the constants appended.
  PipelineVariants(GpuContext& context, Desc base) : context_(context), base_(std::move(base)) {}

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
  Pipeline create(const ComputePipelineDesc& desc) const { return createComputePipeline(context_, desc); }
  Pipeline create(const GraphicsPipelineDesc& desc) const { return createGraphicsPipeline(context_, desc); }

  GpuContext& context_;
  Desc base_;
  mutable std::map<std::vector<uint32_t>, Pipeline> variants_;  // a cache: creating one changes no observable state
};

}  // namespace engine
