#include "modules/clouds/sim/cloud_simulation.h"

#include <algorithm>
#include <cmath>

#include "engine/gpu/buffer_view.h"
#include "engine/gpu/context.h"
#include "engine/gpu/transfer.h"
#include "engine/graph/run_now.h"
#include "modules/clouds/sim/bit_packing.h"
#include "modules/clouds/sim/simulation_footprint.h"

namespace clouds {
namespace {

// The parts a smoothing of `content` goes in: about `partCells` each, at most kMaxSmoothParts, a voxel deep at least.
uint32_t smoothPartsOf(const VoxelBox& content, uint64_t partCells) {
  const glm::uvec3 extent = content.empty() ? glm::uvec3(0u) : content.max - content.min;
  const double cells = static_cast<double>(extent.x) * extent.y * extent.z;
  const double parts = std::ceil(cells / static_cast<double>(std::max<uint64_t>(partCells, 1)));
  const uint32_t most = std::min(CloudSimulation::kMaxSmoothParts, std::max(extent.z, 1u));
  return static_cast<uint32_t>(std::clamp(parts, 1.0, static_cast<double>(most)));
}

// Checked first: the field and start state below take seconds at large grids, and the device may not hold them.
const SimulationSettings& validated(const engine::GpuContext& context, const SimulationSettings& settings) {
  settings.ca.validate();
  checkDeviceHolds(context, settings);
  return settings;
}

}  // namespace

CloudSimulation::CloudSimulation(engine::GpuContext& context, const CloudKernels& kernels,
                                 const SimulationSettings& settings, std::string name, const CaState* initial)
    : context_(context),
      kernels_(kernels),
      settings_(validated(context, settings)),
      name_(std::move(name)),
      field_(ProbabilityField::build(settings.ca)),
      layout_(BitLayout::of(settings.ca.size, settings.ca.extinctionDelay)),
      kernel_(DensityKernel::make(settings.densityRadius)),
      state_(context, layout_, name_ + " state"),
      stepInputs_(context, settings_.ca, field_, layout_, name_) {
  const GridSize& size = settings.ca.size;
  kernelWeights_ = engine::createStorageBuffer(context, densityWeightsData(kernel_), name_ + " density weights");
  kernelWeightTexels_ =
      engine::createBufferView(context, kernelWeights_, VK_FORMAT_R32_SFLOAT, kernelWeights_.name() + " texels");
  pairs_ = engine::Buffer(context, {pairBufferBytes(size, settings.densityPrecision), kStorageUpload | kPairUsage},
                          name_ + " density pairs");
  pairTexels_ = engine::createBufferView(context, pairs_, kPairTexels, pairs_.name() + " texels");
  pairImage_ = engine::Image(context,
                             engine::ImageDesc::image3D({size.x, size.y, size.z}, pairFormat(settings.densityPrecision),
                                                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                                            VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
                             name_ + " density pairs");
  supportGrid_ = SupportGrid::of(size);
  const VkDeviceSize supportBytes = supportGrid_.count() * sizeof(uint32_t);
  stateSupport_ = engine::Buffer(context, {supportBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT}, name_ + " state support");
  // The ray march reads the pair support through a texel view (tests read it back).
  pairSupport_ = engine::Buffer(context,
                                {supportBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
                                name_ + " pair support");
  pairSupportTexels_ = engine::createBufferView(context, pairSupport_, VK_FORMAT_R32_UINT, pairSupport_.name() + " texels");
  const CaState start = initial ? *initial : initialState(settings.ca, field_);
  content_ = simulationContent(settings.ca, field_, start, settings.densityRadius);
  smoothParts_ = smoothPartsOf(content_, settings.smoothPartCells);
  state_.upload(start);
}

CloudSimulation::Imports CloudSimulation::importAll(engine::RenderGraph& graph) {
  Imports imports;
  for (uint32_t i = 0; i < 2; ++i)
    imports.state[i] = graph.importBuffer(name_ + " state " + std::to_string(i), engine::importOf(state_.buffer(i), stateTracking_[i]));
  imports.pairs = graph.importBuffer(name_ + " density pairs", engine::importOf(pairs_, pairsTracking_));
  imports.pairImage = graph.importImage(name_ + " density pair image", engine::importOf(pairImage_, pairImageTracking_));
  imports.stateSupport = graph.importBuffer(name_ + " state support", engine::importOf(stateSupport_, stateSupportTracking_));
  imports.pairSupport = graph.importBuffer(name_ + " pair support", engine::importOf(pairSupport_, pairSupportTracking_));
  return imports;
}

void CloudSimulation::addStep(engine::RenderGraph& graph, Imports& imports) {
  struct Data {
    engine::BufferHandle in, out;
  };
  const uint32_t step = static_cast<uint32_t>(computed_++);
  const uint32_t from = current_;
  current_ ^= 1u;
  imports.state[current_] = graph.addPass<Data>(
      name_ + " ca step",
      [&](engine::PassBuilder& b, Data& d) {
        d.in = b.read(imports.state[from], engine::Access::ComputeSampled);  // through state_.groups(from)
        d.out = b.write(imports.state[current_], engine::Access::ComputeStorageWrite);
      },
      [this, step, from](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        kernels_.step.record(cmd, stepInputs_.forStep(state_.groups(from), r.buffer(d.out)), settings_.ca, field_, step);
      }).out;
}

void CloudSimulation::addSteps(engine::RenderGraph& graph, uint32_t count) {
  Imports imports = importAll(graph);
  for (uint32_t i = 0; i < count; ++i) addStep(graph, imports);
  steps_ = computed_;  // a step that ran ahead counts as one of them
  if (count > 0) historyValid_ = false;
}

void CloudSimulation::runSteps(uint32_t count) {
  // A graph holds its passes until it has run: one graph of 10^5 steps held about 2 KB a step (200 MB for a
  // long warm-up). Batches keep that bounded; a submission per 256 steps costs nothing next to the steps.
  constexpr uint32_t kStepsPerGraph = 256;
  for (uint32_t done = 0; done < count;) {
    const uint32_t steps = std::min(kStepsPerGraph, count - done);
    engine::runGraphNow(context_, [&](engine::RenderGraph& graph) { addSteps(graph, steps); });
    done += steps;
  }
}

VoxelBox CloudSimulation::smoothSlabs(uint32_t first, uint32_t count) const {
  if (content_.empty()) return content_;
  const uint32_t parts = smoothParts_, depth = content_.max.z - content_.min.z;
  VoxelBox slabs = content_;
  slabs.min.z = content_.min.z + depth * first / parts;
  slabs.max.z = content_.min.z + depth * std::min(first + count, parts) / parts;
  return slabs;
}

void CloudSimulation::addSmooth(engine::RenderGraph& graph, Imports& imports, bool reset, const VoxelBox& region) {
  struct Data {
    engine::BufferHandle state, pairs, support;
  };
  imports.pairs = graph.addPass<Data>(
      name_ + " density smooth",
      [&](engine::PassBuilder& b, Data& d) {
        d.state = b.read(imports.state[current_], engine::Access::ComputeSampled);  // through state_.words(current_)
        // The old pairs, and the last support pass's flags of where they are (0, 0) (neither is read when resetting,
        // but the shader binds both).
        d.pairs = b.write(imports.pairs, engine::Access::ComputeSampledStorageWrite);
        d.support = b.read(imports.pairSupport, engine::Access::ComputeSampled);
      },
      [this, reset, region, state = current_](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        const DensitySmoothKernel::Pairs pairs{r.buffer(d.pairs), pairTexels_.get(), pairSupportTexels_.get()};
        kernels_.smooth.record(cmd, state_.words(state), kernelWeightTexels_.get(), pairs, supportGrid_, settings_.ca.size, layout_,
                               kernel_, settings_.densityPrecision, reset, region);
      }).pairs;
}

void CloudSimulation::addSupport(engine::RenderGraph& graph, Imports& imports, bool reset) {
  struct Support {
    engine::BufferHandle state, stateSupport, pairSupport;
  };
  const Support& support = graph.addPass<Support>(
      name_ + " density support",
      [&](engine::PassBuilder& b, Support& d) {
        d.state = b.read(imports.state[current_], engine::Access::ComputeSampled);  // through state_.words(current_)
        d.stateSupport = b.write(imports.stateSupport, engine::Access::ComputeStorageReadWrite);
        d.pairSupport = b.write(imports.pairSupport, engine::Access::ComputeStorageWrite);
      },
      [this, reset, state = current_](const engine::PassResources& r, const Support& d, VkCommandBuffer cmd) {
        kernels_.support.record(cmd, state_.words(state), r.buffer(d.stateSupport), r.buffer(d.pairSupport), settings_.ca.size,
                                layout_, supportGrid_, settings_.densityRadius, reset, content_);
      });
  imports.stateSupport = support.stateSupport;
  imports.pairSupport = support.pairSupport;
}

void CloudSimulation::addPairCopy(engine::RenderGraph& graph, Imports& imports, bool whole) {
  struct Data {
    engine::BufferHandle pairs;
    engine::ImageHandle image;
  };
  imports.pairImage = graph.addPass<Data>(
      name_ + " density upload",
      [&](engine::PassBuilder& b, Data& d) {
        d.pairs = b.read(imports.pairs, engine::Access::TransferSrc);
        d.image = b.write(imports.pairImage, engine::Access::TransferDst);
      },
      [this, whole](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        // Outside the content box the pairs are always (0, 0): after the
        // first, whole copy, only the box changes (half the grid or less for
        // the default cloud).
        const GridSize& size = settings_.ca.size;
        const VoxelBox box = whole ? VoxelBox::of(size) : content_;
        if (box.empty()) return;
        const VkBufferImageCopy region = pairUploadRegion(size, settings_.densityPrecision, box);
        context_.vk().CmdCopyBufferToImage(cmd, r.buffer(d.pairs), r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      }).image;
}

DensityFrame CloudSimulation::addDensityPasses(engine::RenderGraph& graph) {
  Imports imports = importAll(graph);
  addSmooth(graph, imports, true, content_);
  addSupport(graph, imports, true);
  addPairCopy(graph, imports, true);
  smoothedAhead_ = 0;
  historyValid_ = true;
  blend_ = 1.0f;
  return {imports.pairImage, blend_, {imports.pairSupport, pairSupportTexels_.get()}, supportGrid_, content_};
}

double CloudSimulation::clockAt(double seconds) const {
  return *clockOrigin_ + std::max(seconds, 0.0) * settings_.stepsPerSecond;
}

double CloudSimulation::stepsBehind(double seconds) const {
  const double clock = clockAt(seconds);
  return std::floor(clock) - static_cast<double>(steps_);
}

uint32_t CloudSimulation::stepsDue(double seconds, uint32_t maxLag) const {
  if (!settings_.dynamics || !historyValid_ || !clockOrigin_) return 0;
  const double behind = std::min(stepsBehind(seconds), static_cast<double>(maxLag));
  return behind <= 0.0 ? 0u : static_cast<uint32_t>(std::min(behind, static_cast<double>(settings_.maxStepsPerFrame)));
}

float CloudSimulation::blendAt(double seconds) const {
  if (!settings_.dynamics || !historyValid_ || !clockOrigin_) return blend_;
  const double clock = clockAt(seconds);
  return static_cast<float>(std::clamp(clock - static_cast<double>(steps_), 0.0, 1.0));
}

DensityFrame CloudSimulation::addFramePasses(engine::RenderGraph& graph, double seconds, uint32_t maxSteps, uint32_t maxLag) {
  if (!clockOrigin_) clockOrigin_ = static_cast<double>(steps_) + settings_.clockPhase;
  if (!historyValid_) return addDensityPasses(graph);  // first frame: previous = current = the start state
  float blend = 1.0f;
  uint32_t due = 0;
  if (settings_.dynamics) {
    const double lag = stepsBehind(seconds) - static_cast<double>(maxLag);
    if (lag > 0.0) *clockOrigin_ -= lag;  // forgotten: from here the clock runs on
    due = std::min(stepsDue(seconds, maxLag), maxSteps);
    const double clock = clockAt(seconds);
    blend = static_cast<float>(std::clamp(clock - static_cast<double>(steps_ + due), 0.0, 1.0));
  }
  Imports imports = importAll(graph);
  for (uint32_t i = 0; i < due; ++i) {
    const bool ahead = computed_ > steps_;  // this step ran ahead, on an earlier frame (and maybe its smoothing)
    if (!ahead) addStep(graph, imports);
    ++steps_;
    if (due - i > 2) continue;  // only the last two states are blended
    // A step run ahead has had some of its smoothing's parts; the rest run now.
    const uint32_t smoothed = ahead ? smoothedAhead_ : 0;
    if (smoothed < smoothParts_) addSmooth(graph, imports, false, smoothSlabs(smoothed, smoothParts_ - smoothed));
    addSupport(graph, imports, false);
  }
  if (due > 0) {
    smoothedAhead_ = 0;
    addPairCopy(graph, imports, false);
  } else if (sameFrame(seconds)) {
  } else if (shouldStepAhead(seconds)) {
    addStep(graph, imports);
  } else if (computed_ > steps_ && smoothedAhead_ < smoothParts_) {
    // The frames after: the smoothing into the pairs buffer, a part a frame, which the frames do not sample (they
    // sample the image the due frame uploads it to), against the support the image's pairs still have.
    addSmooth(graph, imports, false, smoothSlabs(smoothedAhead_, 1));
    ++smoothedAhead_;
  }
  lastSeconds_ = seconds;
  blend_ = blend;
  return {imports.pairImage, blend_, {imports.pairSupport, pairSupportTexels_.get()}, supportGrid_, content_};
}

bool CloudSimulation::worksAhead(double seconds) const {
  return historyValid_ && clockOrigin_ && !sameFrame(seconds) &&
         (shouldStepAhead(seconds) || (computed_ > steps_ && smoothedAhead_ < smoothParts_));
}

bool CloudSimulation::shouldStepAhead(double seconds) const {
  // Nothing overdue (a step the budget deferred waits its turn), none ahead yet, and the next step falls due
  // within the smoothing's parts and a frame and a half (at the last frame's interval): the CA pass, then a frame a
  // part of the smoothing.
  if (!settings_.dynamics || computed_ != steps_ || !lastSeconds_ || stepsBehind(seconds) >= 1.0) return false;
  const double frame = seconds - *lastSeconds_;
  const double clock = clockAt(seconds);
  const double untilDue = (static_cast<double>(steps_ + 1) - clock) / settings_.stepsPerSecond;
  return frame > 0.0 && untilDue > 0.0 && untilDue <= (smoothParts_ + 1.5) * frame;
}

std::shared_ptr<CloudSimulation> CloudSimulation::continued(const SimulationSettings& settings) {
  if (settings.ca.size != settings_.ca.size)
    throw std::invalid_argument(name_ + ": a simulation goes on only on its own grid");
  CaState state = readState();
  for (uint8_t& timer : state.timer) timer = static_cast<uint8_t>(std::min<uint32_t>(timer, settings.ca.extinctionDelay));
  auto next = std::make_shared<CloudSimulation>(context_, kernels_, settings, name_, &state);
  next->steps_ = next->computed_ = computed_;  // the step index seeds each step's random numbers
  return next;
}

}  // namespace clouds
