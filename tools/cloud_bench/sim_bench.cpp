#include "tools/cloud_bench/sim_bench.h"

#include "engine/gpu/buffer.h"
#include "engine/gpu/buffer_view.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/sim/bit_packing.h"
#include "modules/clouds/sim/ca_cpu.h"
#include "modules/clouds/sim/ca_gpu.h"
#include "modules/clouds/sim/ca_inputs.h"
#include "modules/clouds/sim/ca_state_buffers.h"
#include "modules/clouds/sim/density.h"
#include "modules/clouds/sim/simulation_footprint.h"
#include "tools/cloud_bench/bench_shaders.h"
#include "tools/cloud_bench/code_traffic.h"
#include "tools/cloud_bench/density_bench.h"
#include "shared/clouds_interface.h"

namespace bench {
namespace {

constexpr VkBufferUsageFlags kStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

// A ping-pong pair of state buffers holding `start`.
clouds::CaStatePair statePair(engine::GpuContext& context, const clouds::CaState& start, const clouds::BitLayout& layout,
                              const std::string& name) {
  clouds::CaStatePair pair(context, layout, name);
  pair.upload(start);
  return pair;
}

std::vector<uint32_t> naiveWords(const clouds::CaState& s) {
  std::vector<uint32_t> words(s.size.voxels());
  for (std::size_t v = 0; v < words.size(); ++v)
    words[v] = s.hum[v] | (s.act[v] << 1) | (s.cld[v] << 2) | (s.ext[v] << 3) | (uint32_t{s.timer[v]} << 8);
  return words;
}

clouds::CaState fromNaive(const std::vector<uint32_t>& words, const clouds::GridSize& size) {
  clouds::CaState s(size);
  for (std::size_t v = 0; v < s.size.voxels(); ++v) {
    s.hum[v] = words[v] & 1;
    s.act[v] = (words[v] >> 1) & 1;
    s.cld[v] = (words[v] >> 2) & 1;
    s.ext[v] = (words[v] >> 3) & 1;
    s.timer[v] = static_cast<uint8_t>(words[v] >> 8);
  }
  return s;
}

}  // namespace

SimBenchResult benchmarkSimulation(engine::GpuContext& context, uint32_t edge, const SimBenchOptions& options) {
  SimBenchResult result;
  result.size = edge;
  clouds::CaConfig config;  // the defaults, scaled to the grid
  config.size = {edge, edge, edge};
  config.extinctionDelay = options.extinctionDelay;
  config.rule = clouds::parseRule(options.rule);
  clouds::SimulationSettings settings;
  settings.ca = config;
  clouds::checkDeviceHolds(context, settings);  // before the field's seconds of CPU work
  const clouds::ProbabilityField field = clouds::ProbabilityField::build(config);
  const clouds::BitLayout layout = clouds::BitLayout::of(config.size, config.extinctionDelay);
  engine::FrameRecorder recorder(context, 256);  // timer scopes: three kernels a round

  // A developed cloud: 40 steps in, past the first fill of the shape.
  const clouds::CaState initial = clouds::initialState(config, field);
  const clouds::CaStatePair state = statePair(context, initial, layout, "bench state");
  const clouds::CaStepInputs inputs(context, config, field, layout, "bench");
  const clouds::CaStepKernel step(context);
  uint32_t stepIndex = 0;
  auto recordStep = [&](VkCommandBuffer cmd, int) {
    const uint32_t from = stepIndex % 2;
    step.record(cmd, inputs.forStep(state.groups(from), state.buffer(from ^ 1).get()), config, field, stepIndex);
    ++stepIndex;
  };
  timeGpu(recorder, 40, 0, recordStep);

  const clouds::CaState developed =
      clouds::unpackState(engine::readBufferAs<uint32_t>(context, state.buffer(stepIndex % 2)), config.size, layout);
  result.cloudFraction = developed.cloudFraction();

  // The same state stepped with every probability 0: what the rules alone cost.
  clouds::CaConfig quiet = config;
  quiet.probabilities = {0.0, 0.0, 0.0, 0.0};
  const clouds::ProbabilityField quietField = clouds::ProbabilityField::build(quiet);
  const clouds::CaStatePair scratch = statePair(context, developed, layout, "rules-only");
  // Run i of `kernel` on its own ping-pong pair, which holds the state of step `first`.
  const uint32_t developedStep = stepIndex;
  auto steppingOwnPair = [&](const clouds::CaStepKernel& kernel, const clouds::CaStatePair& pair, const clouds::CaConfig& cloud,
                             const clouds::ProbabilityField& probabilities, uint32_t first) -> RecordFunction {
    return [&, k = &kernel, p = &pair, c = &cloud, f = &probabilities, first](VkCommandBuffer cmd, int i) {
      const auto from = static_cast<uint32_t>(i % 2);
      k->record(cmd, inputs.forStep(p->groups(from), p->buffer(from ^ 1).get()), *c, *f, first + static_cast<uint32_t>(i));
    };
  };
  const RecordFunction recordRulesOnly = steppingOwnPair(step, scratch, quiet, quietField, developedStep);

  // Baseline 1: a copy moving the bytes one step reads and writes: the state
  // in and out, the two event-mask planes and the code lines its candidates touch.
  const std::size_t written = layout.bytes(),
                    read = layout.bytes() + std::size_t{layout.wordsPerPlane} * 8 +
                           codeBytesRead(developed, config, field, layout, developedStep);
  result.bytesMoved = static_cast<double>(read + written);
  // Each invocation writes one uvec4 and reads `folds` (or one more): `read` bytes in all.
  const auto writes = static_cast<uint32_t>(written / 16), reads = static_cast<uint32_t>(read / 16);
  const uint32_t folds = reads / writes, extraReads = reads % writes;
  const engine::Buffer copySource(context, {std::size_t{reads} * 16, kStorage | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
                                  "copy source");
  const engine::Buffer copyTarget(context, {std::size_t{writes} * 16, kStorage}, "copy target");
  const auto copyTexels = engine::createBufferView(context, copySource, VK_FORMAT_R32G32B32A32_UINT, "copy source texels");
  // The copy reading as the step reads (texel fetches), and with storage-buffer loads.
  auto copyPipeline = [&](bool texelReads) {
    return engine::createComputePipeline(
        context, {texelReads ? "copy_baseline (texel reads)" : "copy_baseline (storage reads)", benchShader("copy_baseline.comp"),
                  {clouds::shared::kBenchWorkgroupSize, 1, 1}, sizeof(clouds::shared::CopyBaselinePush), {texelReads ? 1u : 0u}});
  };
  const engine::Pipeline copies[2] = {copyPipeline(true), copyPipeline(false)};
  auto recordingCopy = [&](const engine::Pipeline& copy) -> RecordFunction {
    return [&, c = &copy](VkCommandBuffer cmd, int) {
      c->bind(cmd);
      engine::DescriptorWriter(*c).texelBuffer(0, copyTexels.get()).buffer(1, copySource.get()).buffer(2, copyTarget.get()).push(cmd);
      c->push(cmd, clouds::shared::CopyBaselinePush{{writes, folds, extraReads, 0u}});
      c->dispatch(cmd, writes);
    };
  };
  const RecordFunction recordCopy = recordingCopy(copies[0]), recordStorageCopy = recordingCopy(copies[1]);

  // The step, the rules alone and the copies in rounds, kRunsPerRound runs of
  // each a round: their ratios come from the same minutes, and each side of a
  // ratio from a window a few runs long.
  constexpr int kRunsPerRound = 4;
  std::vector<std::vector<double>> rounds =
      timeGpuRounds(recorder, 2, options.gpuIterations,
                    {repeated(context.vk(), recordStep, kRunsPerRound), repeated(context.vk(), recordRulesOnly, kRunsPerRound),
                     repeated(context.vk(), recordCopy, kRunsPerRound), repeated(context.vk(), recordStorageCopy, kRunsPerRound)});
  for (std::vector<double>& samples : rounds) samples = perRun(std::move(samples), kRunsPerRound);
  result.gpuStep = summarise(rounds[0]);
  result.gpuStepRulesOnly = summarise(rounds[1]);
  result.copyBaseline = summarise(rounds[2]);
  result.storageCopyBaseline = summarise(rounds[3]);
  result.stepOverCopy = medianRatio(rounds[0], rounds[2]);
  result.stepOverStorageCopy = medianRatio(rounds[0], rounds[3]);
  const int comparedRounds = 2 * options.gpuIterations;
  if (!options.compareStep.empty()) {
    // The given step and the built-in one, each on its own copy of the developed state, in rounds.
    const std::vector<uint32_t> spirv = readSpirvFile(options.compareStep);
    const clouds::CaStepKernel variant(context, spirv);
    const clouds::CaStatePair pairs[2] = {statePair(context, developed, layout, "built-in step"),
                                          statePair(context, developed, layout, "compared step")};
    const std::vector<std::vector<double>> times = timeGpuRounds(
        recorder, kComparisonWarmup, comparedRounds,
        {steppingOwnPair(step, pairs[0], config, field, developedStep),
         steppingOwnPair(variant, pairs[1], config, field, developedStep)});
    const int last = (kComparisonWarmup + comparedRounds) % 2;  // the buffer the last run wrote
    result.comparedStep = compared(options.compareStep, times, engine::readBufferAs<uint32_t>(context, pairs[0].buffer(last)) ==
                                                                   engine::readBufferAs<uint32_t>(context, pairs[1].buffer(last)));
  }
  // Each alone again, for the CPU time it takes (timeGpu).
  result.gpuStep.cpuMs = timeGpu(recorder, 0, options.gpuIterations, recordStep).cpuMs;
  result.gpuStepRulesOnly.cpuMs = timeGpu(recorder, 0, options.gpuIterations, recordRulesOnly).cpuMs;
  result.copyBaseline.cpuMs = timeGpu(recorder, 0, options.gpuIterations, recordCopy).cpuMs;
  result.storageCopyBaseline.cpuMs = timeGpu(recorder, 0, options.gpuIterations, recordStorageCopy).cpuMs;

  const DensityBenchResult density = benchmarkDensity(context, recorder, {config, field, initial, state, layout},
                                                     options.gpuIterations, comparedRounds, options.compareDensity);
  result.gpuDensity = density.smoothing;
  result.gpuUpload = density.upload;
  result.comparedDensity = density.compared;

  // Baseline 2: one word per voxel, one invocation per voxel, stepped in
  // rounds with the packed step from the same state; the two must agree.
  std::vector<uint32_t> codes(config.size.voxels());
  for (std::size_t v = 0; v < codes.size(); ++v) codes[v] = field.growth[v] | (uint32_t{field.extinction[v]} << 8);
  const clouds::CaState start =
      clouds::unpackState(engine::readBufferAs<uint32_t>(context, state.buffer(stepIndex % 2)), config.size, layout);
  engine::Buffer naive[2] = {engine::createStorageBuffer(context, naiveWords(start), "naive 0"),
                             engine::Buffer(context, {config.size.voxels() * 4, kStorage | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT}, "naive 1")};
  const engine::Buffer naiveCodes = engine::createStorageBuffer(context, codes, "naive codes");
  const engine::DeviceHandle<VkBufferView> naiveViews[2] = {
      engine::createBufferView(context, naive[0], VK_FORMAT_R32_UINT, "naive 0 texels"),
      engine::createBufferView(context, naive[1], VK_FORMAT_R32_UINT, "naive 1 texels")};
  const auto naiveCodeTexels = engine::createBufferView(context, naiveCodes, VK_FORMAT_R32_UINT, "naive code texels");
  const engine::Pipeline naivePipeline = engine::createComputePipeline(
      context, {"ca_naive", benchShader("ca_naive.comp"), {clouds::shared::kBenchWorkgroupSize, 1, 1},
                sizeof(clouds::shared::NaiveCaPush), {static_cast<uint32_t>(config.rule)}});
  const uint32_t naiveStart = stepIndex;
  auto recordNaive = [&](VkCommandBuffer cmd, int i) {
    const auto from = static_cast<uint32_t>(i % 2);
    naivePipeline.bind(cmd);
    engine::DescriptorWriter(naivePipeline)
        .texelBuffer(0, naiveViews[from].get())
        .buffer(1, naive[from ^ 1].get())
        .texelBuffer(2, naiveCodeTexels.get())
        .push(cmd);
    const uint32_t t = naiveStart + static_cast<uint32_t>(i);
    const uint32_t stepKey = clouds::shared::caStepKey(config.seed, t);
    naivePipeline.push(cmd, clouds::shared::NaiveCaPush{{edge, edge, edge, 0u},
                                                      {stepKey, config.extinctionDelay, clouds::shared::caWordKey(stepKey), 0u},
                                                      {field.humUnit, field.actUnit, field.extUnit, field.packedLevels()}});
    naivePipeline.dispatch(cmd, static_cast<uint32_t>(config.size.voxels()));
  };
  // Each round sets one naive step against kStepsPerRound packed steps (on
  // their own copy of the state), so a burst of load on the shared host falls
  // on a window of comparable length on both sides: against single steps
  // (6 ms at 256^3, the naive one 250 ms) busy minutes had moved the median
  // ratio from about 40x to 23x.
  constexpr int kNaiveWarmup = 1, kStepsPerRound = 8;
  const int naiveRounds = std::max(4, options.gpuIterations / 2);
  const clouds::CaStatePair burstPair = statePair(context, start, layout, "step burst");
  const std::vector<std::vector<double>> naiveTimes = timeGpuRounds(
      recorder, kNaiveWarmup, naiveRounds,
      {repeated(context.vk(), steppingOwnPair(step, burstPair, config, field, naiveStart), kStepsPerRound), recordNaive});
  result.naiveBaseline = summarise(naiveTimes[1]);
  result.naiveOverStep = medianRatio(naiveTimes[1], perRun(naiveTimes[0], kStepsPerRound));
  // The naive shader took kNaiveWarmup + naiveRounds steps from `start`: so does the packed step, for the check.
  timeGpu(recorder, kNaiveWarmup + naiveRounds, 0, recordStep);
  const clouds::CaState naiveState = fromNaive(engine::readBufferAs<uint32_t>(context, naive[(kNaiveWarmup + naiveRounds) % 2]), config.size);
  result.naiveAgrees = clouds::unpackState(engine::readBufferAs<uint32_t>(context, state.buffer(stepIndex % 2)), config.size, layout) == naiveState;

  if (options.cpu) {
    const clouds::CpuAutomaton cpu(config, field);
    clouds::CaState a = developed, b(config.size);
    const int iterations = edge >= 256 ? 1 : edge >= 128 ? 2 : 5;
    result.cpuStep = timeCpu(0, iterations, [&](int i) {
      cpu.step(a, b, stepIndex + static_cast<uint32_t>(i));
      std::swap(a, b);
    });
    const clouds::DensityKernel kernel = clouds::DensityKernel::make(kBenchDensityRadius);
    result.cpuDensity = timeCpu(0, iterations, [&](int) { clouds::smoothDensity(a, kernel); });
  }
  return result;
}

}  // namespace bench
