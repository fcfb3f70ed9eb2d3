#pragma once
// One cloud's simulation on the GPU and its render-graph adapter: the
// ping-pong CA state, the threshold codes, the last two smoothed states and
// the density image, all persistent and imported into each frame's graph.
// The CA steps at its own rate, independent of the frame rate; a cloud with
// dynamics off adds no CA pass at all.
#include <memory>
#include <string>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/sim/ca_gpu.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/density_gpu.h"

namespace clouds {

// The pipelines, shared by every cloud.
struct CloudKernels {
  explicit CloudKernels(engine::GpuContext& context) : step(context), smooth(context), blend(context) {}
  CaStepKernel step;
  DensitySmoothKernel smooth;
  DensityBlendKernel blend;
};

struct SimulationSettings {
  CaConfig ca;
  uint32_t densityRadius = 1;
  VkFormat densityFormat = VK_FORMAT_R16_SFLOAT;  // R16F filters fast; R32F for exact comparisons
  double stepsPerSecond = 10.0;
  bool dynamics = true;
  // A frame runs at most this many steps; when it falls further behind, the
  // simulation clock slows down rather than stalling the frame.
  uint32_t maxStepsPerFrame = 4;
};

class CloudSimulation {
 public:
  // Starts from `initial`, or from initialState(config) when null.
  CloudSimulation(engine::GpuContext& context, const CloudKernels& kernels, const SimulationSettings& settings,
                  std::string name, const CaState* initial = nullptr);

  // Each graph gets one of the three add* calls (each imports the cloud's resources).
  //
  // This frame's passes for time `seconds`: the CA steps due, smoothing of the
  // newest states and the temporal blend. Returns the density image, valid to
  // sample in later passes (it is imported: unchanged frames add no pass).
  engine::ImageHandle addFramePasses(engine::RenderGraph& graph, double seconds);
  // Exactly `count` CA steps and nothing else (tools, tests, benchmarks).
  void addSteps(engine::RenderGraph& graph, uint32_t count);
  // Smooths the current state into both history slots and blends (tools, tests).
  engine::ImageHandle addDensityPasses(engine::RenderGraph& graph, float blend);

  uint64_t steps() const { return steps_; }
  float blendFactor() const { return blend_; }
  const SimulationSettings& settings() const { return settings_; }
  const ProbabilityField& field() const { return field_; }
  const engine::Image& densityImage() const { return density_; }

  // Between frames (the caller's last frame must have finished).
  CaState readState();
  std::vector<float> readDensity();
  std::vector<float> readSmoothed(bool current);
  void resetState(const CaState& state, uint64_t step = 0);

 private:
  // The cloud's persistent resources in one graph, imported once.
  struct Imports {
    engine::BufferHandle state[2];
    engine::ImageHandle smoothed[2];
    engine::ImageHandle density;
  };
  Imports importAll(engine::RenderGraph& graph);
  void addStep(engine::RenderGraph& graph, Imports& imports);
  void addSmooth(engine::RenderGraph& graph, Imports& imports, uint32_t slot);
  engine::ImageHandle addBlend(engine::RenderGraph& graph, Imports& imports);
  std::vector<float> readFloatImage(const engine::Image& image, engine::ResourceState& state);

  engine::GpuContext& context_;
  const CloudKernels& kernels_;
  SimulationSettings settings_;
  std::string name_;
  ProbabilityField field_;
  BitLayout layout_;
  DensityKernel kernel_;

  engine::Buffer state_[2];
  engine::ResourceState stateTracking_[2];
  uint32_t current_ = 0;
  engine::Buffer growthCodes_, extinctionCodes_, windRates_, kernelTaps_;
  engine::Image smoothed_[2];  // [newest] and [newest ^ 1]
  engine::ResourceState smoothedTracking_[2];
  uint32_t newest_ = 0;
  engine::Image density_;
  engine::ResourceState densityTracking_;

  uint64_t steps_ = 0;
  float blend_ = 0.0f;
  bool historyValid_ = false;  // smoothed_ holds the current state
  bool densityValid_ = false;
};

}  // namespace clouds
