#include "modules/clouds/sim/cloud_simulation.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "engine/gpu/context.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/sim/bit_packing.h"

namespace clouds {
namespace {

constexpr VkBufferUsageFlags kStorageUpload =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

engine::Buffer uploaded(engine::GpuContext& context, std::span<const std::byte> bytes, const std::string& name) {
  engine::Buffer buffer(context, {std::max<std::size_t>(bytes.size(), 16), kStorageUpload}, name);
  engine::uploadToBuffer(context, buffer, bytes);
  return buffer;
}

engine::Image volume(engine::GpuContext& context, const GridSize& size, VkFormat format, const std::string& name) {
  return engine::Image(context,
                       engine::ImageDesc::image3D({size.x, size.y, size.z}, format,
                                                  VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
                       name);
}

}  // namespace

CloudSimulation::CloudSimulation(engine::GpuContext& context, const CloudKernels& kernels,
                                 const SimulationSettings& settings, std::string name, const CaState* initial)
    : context_(context),
      kernels_(kernels),
      settings_(settings),
      name_(std::move(name)),
      field_((settings.ca.validate(), ProbabilityField::build(settings.ca))),
      layout_(BitLayout::of(settings.ca.size, settings.ca.extinctionDelay)),
      kernel_(DensityKernel::make(settings.densityRadius)) {
  const GridSize& size = settings.ca.size;
  for (uint32_t i = 0; i < 2; ++i) state_[i] = engine::Buffer(context, {layout_.bytes(), kStorageUpload}, name_ + " state " + std::to_string(i));
  const auto growth = packCodes(field_.growth, size, layout_), extinction = packCodes(field_.extinction, size, layout_);
  growthCodes_ = uploaded(context, std::as_bytes(std::span(growth)), name_ + " growth codes");
  extinctionCodes_ = uploaded(context, std::as_bytes(std::span(extinction)), name_ + " extinction codes");
  const std::vector<uint32_t> wind = settings.ca.wind.ratesFixed(size.y);
  windRates_ = uploaded(context, std::as_bytes(std::span(wind)), name_ + " wind rates");
  const std::vector<float> taps = kernelTapsData(kernel_);
  kernelTaps_ = uploaded(context, std::as_bytes(std::span(taps)), name_ + " density kernel");
  for (uint32_t i = 0; i < 2; ++i) smoothed_[i] = volume(context, size, VK_FORMAT_R32_SFLOAT, name_ + " smoothed " + std::to_string(i));
  density_ = volume(context, size, settings.densityFormat, name_ + " density");
  resetState(initial ? *initial : initialState(settings.ca, field_));
}

void CloudSimulation::resetState(const CaState& state, uint64_t step) {
  const std::vector<uint32_t> words = packState(state, layout_);
  engine::uploadToBuffer(context_, state_[0], std::as_bytes(std::span(words)));
  current_ = 0;
  stateTracking_[0] = stateTracking_[1] = engine::ResourceState{};
  steps_ = step;
  historyValid_ = densityValid_ = false;
}

CloudSimulation::Imports CloudSimulation::importAll(engine::RenderGraph& graph) {
  Imports imports;
  for (uint32_t i = 0; i < 2; ++i) {
    const std::string index = std::to_string(i);
    imports.state[i] = graph.importBuffer(name_ + " state " + index, engine::importOf(state_[i], stateTracking_[i]));
    imports.smoothed[i] = graph.importImage(name_ + " smoothed " + index, engine::importOf(smoothed_[i], smoothedTracking_[i]));
  }
  imports.density = graph.importImage(name_ + " density", engine::importOf(density_, densityTracking_));
  return imports;
}

void CloudSimulation::addStep(engine::RenderGraph& graph, Imports& imports) {
  struct Data {
    engine::BufferHandle in, out;
  };
  const uint32_t step = static_cast<uint32_t>(steps_++);
  const uint32_t from = current_;
  current_ ^= 1u;
  imports.state[current_] = graph.addPass<Data>(
      name_ + " ca step",
      [&](engine::PassBuilder& b, Data& d) {
        d.in = b.read(imports.state[from], engine::Access::ComputeStorageRead);
        d.out = b.write(imports.state[current_], engine::Access::ComputeStorageWrite);
      },
      [this, step](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        const CaStepBuffers buffers{r.buffer(d.in), r.buffer(d.out), growthCodes_.get(), extinctionCodes_.get(),
                                    windRates_.get()};
        kernels_.step.record(cmd, buffers, settings_.ca, field_, step);
      }).out;
}

void CloudSimulation::addSteps(engine::RenderGraph& graph, uint32_t count) {
  Imports imports = importAll(graph);
  for (uint32_t i = 0; i < count; ++i) addStep(graph, imports);
  if (count > 0) historyValid_ = densityValid_ = false;
}

void CloudSimulation::addSmooth(engine::RenderGraph& graph, Imports& imports, uint32_t slot) {
  struct Data {
    engine::BufferHandle state;
    engine::ImageHandle smoothed;
  };
  imports.smoothed[slot] = graph.addPass<Data>(
      name_ + " density smooth",
      [&](engine::PassBuilder& b, Data& d) {
        d.state = b.read(imports.state[current_], engine::Access::ComputeStorageRead);
        d.smoothed = b.write(imports.smoothed[slot], engine::Access::ComputeStorageWrite);
      },
      [this](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        kernels_.smooth.record(cmd, r.buffer(d.state), kernelTaps_.get(), r.view(d.smoothed), settings_.ca.size, layout_, kernel_);
      }).smoothed;
}

engine::ImageHandle CloudSimulation::addBlend(engine::RenderGraph& graph, Imports& imports) {
  struct Data {
    engine::ImageHandle previous, current, density;
  };
  densityValid_ = true;
  const float blend = blend_;
  const uint32_t newest = newest_;
  return graph.addPass<Data>(
      name_ + " density blend",
      [&](engine::PassBuilder& b, Data& d) {
        d.previous = b.read(imports.smoothed[newest ^ 1u], engine::Access::ComputeStorageRead);
        d.current = b.read(imports.smoothed[newest], engine::Access::ComputeStorageRead);
        d.density = b.write(imports.density, engine::Access::ComputeStorageWrite);
      },
      [this, blend](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        kernels_.blend.record(cmd, r.view(d.previous), r.view(d.current), r.view(d.density), settings_.ca.size, blend);
      }).density;
}

engine::ImageHandle CloudSimulation::addDensityPasses(engine::RenderGraph& graph, float blend) {
  Imports imports = importAll(graph);
  addSmooth(graph, imports, 0);
  addSmooth(graph, imports, 1);
  historyValid_ = true;
  blend_ = blend;
  return addBlend(graph, imports);
}

engine::ImageHandle CloudSimulation::addFramePasses(engine::RenderGraph& graph, double seconds) {
  // First frame: both history slots hold the start state.
  if (!historyValid_) return addDensityPasses(graph, settings_.dynamics ? 0.0f : 1.0f);
  float blend = 1.0f;
  uint32_t due = 0;
  if (settings_.dynamics) {
    const double clock = std::max(seconds, 0.0) * settings_.stepsPerSecond;
    const auto target = static_cast<uint64_t>(std::floor(clock));
    due = static_cast<uint32_t>(std::min<uint64_t>(target > steps_ ? target - steps_ : 0, settings_.maxStepsPerFrame));
    blend = static_cast<float>(std::clamp(clock - static_cast<double>(steps_ + due), 0.0, 1.0));
  }
  Imports imports = importAll(graph);
  for (uint32_t i = 0; i < due; ++i) {
    addStep(graph, imports);
    if (due - i <= 2) {  // only the last two states are blended
      newest_ ^= 1u;
      addSmooth(graph, imports, newest_);
    }
  }
  if (due == 0 && densityValid_ && blend == blend_) return imports.density;  // nothing changed: no pass
  blend_ = blend;
  return addBlend(graph, imports);
}

CaState CloudSimulation::readState() {
  const std::vector<std::byte> bytes = engine::readBuffer(context_, state_[current_]);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return unpackState(words, settings_.ca.size, layout_);
}

std::vector<float> CloudSimulation::readFloatImage(const engine::Image& image, engine::ResourceState& state) {
  const std::vector<std::byte> bytes = engine::readImage(context_, image, state.layout);
  std::vector<float> values(settings_.ca.size.voxels());
  if (image.format() == VK_FORMAT_R32_SFLOAT) {
    std::memcpy(values.data(), bytes.data(), values.size() * 4);
  } else {
    for (std::size_t i = 0; i < values.size(); ++i) {
      uint16_t half;
      std::memcpy(&half, &bytes[i * 2], 2);
      values[i] = glm::unpackHalf1x16(half);
    }
  }
  return values;
}

std::vector<float> CloudSimulation::readDensity() { return readFloatImage(density_, densityTracking_); }

std::vector<float> CloudSimulation::readSmoothed(bool current) {
  const uint32_t slot = current ? newest_ : newest_ ^ 1u;
  return readFloatImage(smoothed_[slot], smoothedTracking_[slot]);
}

}  // namespace clouds
