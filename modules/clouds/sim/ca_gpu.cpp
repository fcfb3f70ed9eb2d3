#include "modules/clouds/sim/ca_gpu.h"

#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/clouds_interface.h"

namespace clouds {

static_assert(static_cast<uint32_t>(NeighbourRule::Dobashi) == shared::kRuleDobashi);
static_assert(static_cast<uint32_t>(NeighbourRule::DobashiWind) == shared::kRuleDobashiWind);
static_assert(static_cast<uint32_t>(NeighbourRule::Fan2014) == shared::kRuleFan2014);

CaStepKernel::CaStepKernel(engine::GpuContext& context, std::span<const uint32_t> spirv)
    : pipelines_(context, {spirv.empty() ? "ca_step" : "ca_step (given SPIR-V)", spirv.empty() ? cloudShader("ca_step.comp") : spirv, {shared::kCaWorkgroupSize, 1, 1}, sizeof(shared::CaStepPush)}) {}

void CaStepKernel::record(VkCommandBuffer cmd, const CaStepBuffers& buffers, const CaConfig& config,
                          const ProbabilityField& field, uint32_t step) const {
  const BitLayout layout = BitLayout::of(config.size, config.extinctionDelay);
  shared::CaStepPush push{};
  push.size = {config.size.x, config.size.y, config.size.z, layout.wordsPerRow};
  push.planes = {layout.wordsPerPlane, 0u, config.extinctionDelay, 0u};
  const uint32_t stepKey = shared::caStepKey(config.seed, step);
  push.random = {stepKey, step, 0u, shared::caWordKey(stepKey)};
  push.thresholds = {field.humUnit, field.actUnit, field.extUnit, 0u};
  // What the cloud fixes for its life, in the shader's constant_id order.
  const engine::Pipeline& pipeline = pipelines_.get(
      {layout.timerBits, static_cast<uint32_t>(config.rule), field.humLevels(), field.actLevels(), field.extLevels(),
       config.wind.enabled ? 1u : 0u});
  pipeline.bind(cmd);
  engine::DescriptorWriter(pipeline)
      .texelBuffer(0, buffers.stateIn)
      .buffer(1, buffers.stateOut)
      .texelBuffer(2, buffers.growthCodes)
      .texelBuffer(3, buffers.extinctionCodes)
      .texelBuffer(4, buffers.windRates)
      .texelBuffer(5, buffers.eventMasks)
      .push(cmd);
  pipeline.push(cmd, push);
  pipeline.dispatch(cmd, layout.wordsPerPlane / shared::kWordsPerGroup);  // one group of 4 words per invocation
}

}  // namespace clouds
