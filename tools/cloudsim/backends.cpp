#include "tools/cloudsim/backends.h"

#include <iostream>

#include "engine/core/input_error.h"
#include "engine/gpu/context.h"
#include "engine/graph/run_now.h"
#include "modules/clouds/sim/ca_cpu.h"
#include "modules/clouds/sim/density.h"

namespace cloudsim {
namespace {

class CpuBackend final : public Backend {
 public:
  CpuBackend(const clouds::SimulationSettings& settings, const clouds::CaState* initial)
      : settings_(settings),
        field_(clouds::ProbabilityField::build(settings.ca)),
        automaton_(settings.ca, field_),
        state_(initial ? *initial : clouds::initialState(settings.ca, field_)),
        next_(settings.ca.size) {}

  void step(uint32_t count) override {
    for (uint32_t i = 0; i < count; ++i) {
      automaton_.step(state_, next_, steps_++);
      std::swap(state_, next_);
    }
  }
  clouds::CaState state() override { return state_; }
  std::vector<float> density() override {
    return clouds::smoothDensity(state_, clouds::DensityKernel::make(settings_.densityRadius));
  }

 private:
  clouds::SimulationSettings settings_;
  clouds::ProbabilityField field_;
  clouds::CpuAutomaton automaton_;
  clouds::CaState state_, next_;
  uint32_t steps_ = 0;
};

class GpuBackend final : public Backend {
 public:
  GpuBackend(const clouds::SimulationSettings& settings, const clouds::CaState* initial, const std::string& device,
             bool validation)
      : context_(options(device, validation)), kernels_(context_),
        simulation_(context_, kernels_, settings, "cloud", initial) {
    std::cout << "device: " << context_.deviceName() << "\n";
  }

  void step(uint32_t count) override {
    simulation_.runSteps(count);
  }
  clouds::CaState state() override { return simulation_.readState(); }
  std::vector<float> density() override {
    engine::runGraphNow(context_, [&](engine::RenderGraph& graph) { simulation_.addDensityPasses(graph); });
    return simulation_.readDensity(1.0f);
  }
  int finish() override { return engine::reportValidation(context_, std::cout); }

 private:
  static engine::GpuContextOptions options(const std::string& device, bool validation) {
    engine::GpuContextOptions o;
    o.deviceName = device;
    o.validation = validation || engine::validationRequestedByEnvironment();
    return o;
  }
  engine::GpuContext context_;
  clouds::CloudKernels kernels_;
  clouds::CloudSimulation simulation_;
};

}  // namespace

std::unique_ptr<Backend> makeCpuBackend(const clouds::SimulationSettings& settings, const clouds::CaState* initial) {
  // The oracle holds two states of 5 bytes a voxel besides its fields: 1024^3 took 12 GB and over a minute a step.
  constexpr std::size_t kMaxCpuVoxels = std::size_t{512} * 512 * 512;
  if (settings.ca.size.voxels() > kMaxCpuVoxels)
    throw engine::InputError("--backend cpu: a " + settings.ca.size.text() + " grid is beyond the CPU oracle's " +
                             std::to_string(kMaxCpuVoxels) + " voxels (512^3); the gpu backend steps it");
  return std::make_unique<CpuBackend>(settings, initial);
}

std::unique_ptr<Backend> makeGpuBackend(const clouds::SimulationSettings& settings, const clouds::CaState* initial,
                                        const std::string& device, bool validation) {
  return std::make_unique<GpuBackend>(settings, initial, device, validation);
}

}  // namespace cloudsim
