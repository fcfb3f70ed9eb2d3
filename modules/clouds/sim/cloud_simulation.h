#pragma once
// One cloud's simulation on the GPU and its render-graph adapter: the
// ping-pong CA state, the threshold codes, and the density pairs (the
// smoothed previous and current states, as a buffer the smoothing writes and
// a 3D image consumers sample), all persistent and imported into each
// frame's graph. The CA steps at its own rate, independent of the frame
// rate; a cloud with dynamics off adds no CA pass at all.
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/sim/ca_gpu.h"
#include "modules/clouds/sim/ca_inputs.h"
#include "modules/clouds/sim/ca_state_buffers.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/content_bounds.h"
#include "modules/clouds/sim/density_gpu.h"
#include "modules/clouds/sim/density_support.h"

namespace clouds {

// The pipelines, shared by every cloud.
struct CloudKernels {
  explicit CloudKernels(engine::GpuContext& context) : step(context), smooth(context), blend(context), support(context) {}
  CaStepKernel step;
  DensitySmoothKernel smooth;
  DensityBlendKernel blend;
  DensitySupportKernel support;
};

struct SimulationSettings {
  CaConfig ca;
  uint32_t densityRadius = 1;
  DensityPrecision densityPrecision = DensityPrecision::Half;
  double stepsPerSecond = 10.0;
  bool dynamics = true;
  // A frame runs at most this many steps; further behind, the simulation
  // catches up over the following frames rather than stalling one.
  uint32_t maxStepsPerFrame = 4;
  // Where in a step the clock starts, in [0, 1): clouds of one rate given
  // different phases step on different frames.
  double clockPhase = 0.0;
  // A step's smoothing run ahead goes in parts of about this many cells of the content box (slabs along z), a
  // frame each, so that no frame carries a large grid's whole smoothing (27 ms at 256^3 on lavapipe); at most
  // kMaxSmoothParts.
  uint64_t smoothPartCells = 4ull << 20;
};

// What a frame samples: the density pair image (previous, current smoothed
// state in r and g) and where between them this frame lies.
struct DensityFrame {
  engine::ImageHandle pairs;
  float blend = 0.0f;  // density = blendDensityPair(texture(pairs).rg, blend)
  engine::TexelBufferHandle support;  // one flag per brick where the density can be non-zero (R32_UINT view)
  SupportGrid supportGrid;
  VoxelBox content;                 // where the density can ever be non-zero (content_bounds.h)
};

class CloudSimulation {
 public:
  static constexpr uint32_t kMaxSmoothParts = 4;  // SimulationSettings::smoothPartCells
  // Starts from `initial`, or from initialState(config) when null.
  CloudSimulation(engine::GpuContext& context, const CloudKernels& kernels, const SimulationSettings& settings,
                  std::string name, const CaState* initial = nullptr);

  // Each graph gets one of the three add* calls (each imports the cloud's resources).
  //
  // This frame's passes for time `seconds`: the CA steps due and smoothing of
  // the newest states into the pairs. The clock counts from the step the
  // simulation is at on its first frame (after a warm-up, say). The pair image is valid to sample in
  // later passes (it is imported: frames where nothing changed add no pass).
  // At most `maxSteps` steps run; a simulation more than `maxLag` steps behind
  // its clock forgets the rest (it slows down rather than racing to catch up).
  // A frame with no step due within two frames of the next one (more for a
  // smoothing in parts: smoothParts_) runs that step's CA pass ahead, and the
  // frames after it the smoothing, a part a frame, so no frame carries a
  // whole step (the support pass and the upload stay on the frame it falls
  // due, where what the frames sample changes; parts left run there).
  DensityFrame addFramePasses(engine::RenderGraph& graph, double seconds, uint32_t maxSteps = UINT32_MAX,
                              uint32_t maxLag = UINT32_MAX);
  // The steps addFramePasses would run at `seconds` without a `maxSteps`.
  uint32_t stepsDue(double seconds, uint32_t maxLag = UINT32_MAX) const;
  // Whether a frame at `seconds` that runs no step runs a step's CA pass or its smoothing ahead.
  bool worksAhead(double seconds) const;
  // The blend factor a frame at `seconds` would get if it ran no step (the current one before the first frame).
  float blendAt(double seconds) const;
  // Exactly `count` CA steps and nothing else (tools, tests, benchmarks).
  void addSteps(engine::RenderGraph& graph, uint32_t count);
  // The same, submitted now and waited for (a warm-up at load time).
  void runSteps(uint32_t count);
  // Smooths the current state into both halves of the pairs (tools, tests).
  DensityFrame addDensityPasses(engine::RenderGraph& graph);

  // A simulation of `settings` (the same grid) that goes on from this one's current state and step count: the
  // same random numbers follow. Timers longer than a shorter t_ext are cut to it. Reads the state back (the
  // frames that step this one must have been submitted, to this queue); this one stays valid for them.
  std::shared_ptr<CloudSimulation> continued(const SimulationSettings& settings);

  uint64_t steps() const { return steps_; }  // shown: a step run ahead counts once it is due
  float blendFactor() const { return blend_; }
  const SimulationSettings& settings() const { return settings_; }

  // Between frames (the caller's last frame must have finished). The newest state run: one step past steps()
  // when the next step ran ahead.
  CaState readState();
  // The blended density at `a` (default: this frame's blend factor), blended on the GPU.
  std::vector<float> readDensity(float a);
  std::vector<float> readDensity() { return readDensity(blend_); }
  std::vector<glm::vec2> readPairs();  // the pairs buffer: may hold the next step's smoothing already
  // The pairs as the sampled image holds them (what consumers see), x fastest.
  std::vector<glm::vec2> readPairImage();
  // The pair support's flags, one per brick (SupportGrid's x-fastest order).
  std::vector<uint32_t> readPairSupport();

 private:
  static constexpr VkBufferUsageFlags kStorageUpload =
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  // The cloud's persistent resources in one graph, imported once.
  struct Imports {
    engine::BufferHandle state[2];
    engine::BufferHandle pairs;
    engine::ImageHandle pairImage;
    engine::BufferHandle stateSupport, pairSupport;
  };
  Imports importAll(engine::RenderGraph& graph);
  // The clock's step at `seconds` (its origin set).
  double clockAt(double seconds) const;
  // How many whole steps the simulation is behind its clock at `seconds` (negative: ahead).
  double stepsBehind(double seconds) const;
  void addStep(engine::RenderGraph& graph, Imports& imports);
  // Whether a frame at `seconds` with no step due runs the next step's CA pass ahead.
  bool shouldStepAhead(double seconds) const;
  // Whether `seconds` is the last call's frame again (a host's record() after its recordShadows()): such a call
  // adds no work ahead, so a step's CA pass and its smoothing run ahead on frames of their own (both on one frame had
  // been 32-40 ms at 256^3).
  bool sameFrame(double seconds) const { return lastSeconds_ && seconds == *lastSeconds_; }
  // `count` of the smoothing's parts (smoothParts_) from `first`: slabs of the content box along z.
  VoxelBox smoothSlabs(uint32_t first, uint32_t count) const;
  // The newest state smoothed into the pairs buffer over `region` (the whole grid when resetting), and the support
  // pass that then gives the pairs' bricks.
  void addSmooth(engine::RenderGraph& graph, Imports& imports, bool reset, const VoxelBox& region);
  void addSupport(engine::RenderGraph& graph, Imports& imports, bool reset);
  // `whole`: the whole grid, else the content box (the pairs are (0, 0) outside it).
  void addPairCopy(engine::RenderGraph& graph, Imports& imports, bool whole);
  // Pairs stored `rowLength` to a row of x, in this cloud's precision.
  std::vector<glm::vec2> decodePairs(const std::vector<std::byte>& bytes, uint32_t rowLength) const;

  engine::GpuContext& context_;
  const CloudKernels& kernels_;
  SimulationSettings settings_;
  std::string name_;
  ProbabilityField field_;
  BitLayout layout_;
  DensityKernel kernel_;

  CaStatePair state_;
  engine::ResourceState stateTracking_[2];
  uint32_t current_ = 0;
  CaStepInputs stepInputs_;
  engine::Buffer kernelWeights_;
  engine::DeviceHandle<VkBufferView> kernelWeightTexels_;
  engine::Buffer pairs_;  // one pair per voxel, x fastest
  engine::DeviceHandle<VkBufferView> pairTexels_;  // kPairTexels, what the smoothing reads the old pairs through
  engine::ResourceState pairsTracking_;
  SupportGrid supportGrid_;
  engine::Buffer stateSupport_, pairSupport_;
  engine::DeviceHandle<VkBufferView> pairSupportTexels_;
  engine::ResourceState stateSupportTracking_, pairSupportTracking_;
  engine::Image pairImage_;
  engine::ResourceState pairImageTracking_;

  // Steps shown (the pairs hold the last two) and steps run: one more when the next step's CA pass ran ahead,
  // on a frame before the one it falls due on, so that frame carries only the smoothing and upload.
  uint64_t steps_ = 0, computed_ = 0;
  std::optional<double> lastSeconds_;  // the last frame's time
  uint32_t smoothedAhead_ = 0;  // parts of the step run ahead smoothed into the pairs buffer (not yet shown)
  // The clock's step at time 0: steps_ at the first frame plus the phase, less the steps forgotten.
  std::optional<double> clockOrigin_;
  float blend_ = 0.0f;
  bool historyValid_ = false;  // the pairs hold the current state
  VoxelBox content_;
  uint32_t smoothParts_ = 1;  // the parts a step's smoothing run ahead goes in (SimulationSettings::smoothPartCells)
};

}  // namespace clouds
