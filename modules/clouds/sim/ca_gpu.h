#pragma once
// The CA step on the GPU: a plain class that records one step into a
// command buffer, given explicit buffers and texel views of them
// (CaStatePair, CaStepInputs). It knows nothing of the render
// graph (CloudSimulation adds it as a pass), so an engine with its own
// VkDevice and synchronisation can drive it directly.
#include <vulkan/vulkan.h>


#include <span>

#include "engine/gpu/pipeline_variants.h"
#include "modules/clouds/sim/ca_config.h"
#include "modules/clouds/sim/probability_field.h"
#include "shared/clouds_interface.h"

namespace engine {
class GpuContext;
}

namespace clouds {

// The step reads its inputs through texel-buffer views (a vector gather on
// lavapipe, where a storage-buffer load loops over the SIMD lanes): views of
// kCaWordTexels over the state and the event masks, of kCaUintTexels over
// the threshold codes and the wind rates.
inline constexpr VkFormat kCaWordTexels = VK_FORMAT_R32G32B32A32_UINT;  // one uvec4 group of state words a texel
inline constexpr VkFormat kCaUintTexels = VK_FORMAT_R32_UINT;

struct CaStepBuffers {
  VkBufferView stateIn = VK_NULL_HANDLE;  // BitLayout::bytes(), read (kCaWordTexels)
  VkBuffer stateOut = VK_NULL_HANDLE;     // same size, written
  VkBufferView growthCodes = VK_NULL_HANDLE;
  VkBufferView extinctionCodes = VK_NULL_HANDLE;
  VkBufferView windRates = VK_NULL_HANDLE;  // one uint per layer (16.16 cells per step)
  VkBufferView eventMasks = VK_NULL_HANDLE;  // packEventMasks()
};

class CaStepKernel {
 public:
  // `spirv`: another build of ca_step.comp instead of the embedded one (a
  // benchmark comparing variants); its bindings, push constants and
  // specialization constants must match, or pipeline creation says which differ.
  explicit CaStepKernel(engine::GpuContext& context, std::span<const uint32_t> spirv = {});

  // Records state(step) -> state(step + 1). The caller orders it after the
  // writes of stateIn and before the reads of stateOut.
  void record(VkCommandBuffer cmd, const CaStepBuffers& buffers, const CaConfig& config,
              const ProbabilityField& field, uint32_t step) const;

 private:
  // One per timer-plane count, rule and candidate levels (specialization
  // constants of the step): a scene's clouds share one or a few.
  engine::PipelineVariants<engine::ComputePipelineDesc> pipelines_;
};

}  // namespace clouds
