#include "modules/clouds/sim/ca_gpu.h"

#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/clouds_interface.h"

namespace clouds {

static_assert(static_cast<uint32_t>(NeighbourRule::Dobashi) == shared::kRuleDobashi);
static_assert(static_cast<uint32_t>(NeighbourRule::DobashiWind) == shared::kRuleDobashiWind);
static_assert(static_cast<uint32_t>(NeighbourRule::Fan2014) == shared::kRuleFan2014);

CaStepKernel::CaStepKernel(engine::GpuContext& context) : context_(context) {}

const engine::Pipeline& CaStepKernel::pipelineFor(uint32_t timerBits, NeighbourRule rule, const ProbabilityField& field) const {
  const auto ruleIndex = static_cast<uint32_t>(rule);
  const std::vector<uint32_t> constants = {timerBits, ruleIndex, field.humLevels(), field.actLevels(), field.extLevels()};
  auto found = pipelines_.find(constants);
  if (found == pipelines_.end()) {
    std::string name = "ca_step (";
    for (uint32_t c : constants) name += (name.back() == '(' ? "" : ", ") + std::to_string(c);
    found = pipelines_
                .emplace(constants, engine::createComputePipeline(context_, {name + ")", cloudShader("ca_step.comp"),
                                                                              {shared::kCaWorkgroupSize, 1, 1},
                                                                              sizeof(shared::CaStepPush), constants}))
                .first;
  }
  return found->second;
}

void CaStepKernel::record(VkCommandBuffer cmd, const CaStepBuffers& buffers, const CaConfig& config,
                          const ProbabilityField& field, uint32_t step) const {
  const BitLayout layout = BitLayout::of(config.size, config.extinctionDelay);
  shared::CaStepPush push{};
  push.size = {config.size.x, config.size.y, config.size.z, layout.wordsPerRow};
  push.planes = {layout.wordsPerPlane, 0u, config.extinctionDelay, 0u};
  const uint32_t stepKey = shared::caStepKey(config.seed, step);
  push.random = {stepKey, step, config.wind.enabled ? 1u : 0u, shared::caWordKey(stepKey)};
  push.thresholds = {field.humUnit, field.actUnit, field.extUnit, 0u};
  const engine::Pipeline& pipeline = pipelineFor(layout.timerBits, config.rule, field);
  pipeline.bind(cmd);
  engine::DescriptorWriter(pipeline)
      .buffer(0, buffers.stateIn)
      .buffer(1, buffers.stateOut)
      .buffer(2, buffers.growthCodes)
      .buffer(3, buffers.extinctionCodes)
      .buffer(4, buffers.windRates)
      .buffer(5, buffers.eventMasks)
      .push(cmd);
  pipeline.push(cmd, push);
  pipeline.dispatch(cmd, layout.wordsPerPlane / shared::kWordsPerGroup);  // one group of 4 words per invocation
}

}  // namespace clouds
