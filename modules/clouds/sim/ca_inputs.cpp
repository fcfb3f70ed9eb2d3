#include "modules/clouds/sim/ca_inputs.h"

#include <span>

#include "engine/gpu/buffer_view.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/sim/bit_packing.h"

namespace clouds {
namespace {

template <typename T>
engine::Buffer upload(engine::GpuContext& context, const std::vector<T>& values, const std::string& name) {
  return engine::createStorageBuffer(context, std::as_bytes(std::span(values)), name);
}

}  // namespace

CaStepInputs::CaStepInputs(engine::GpuContext& context, const CaConfig& config, const ProbabilityField& field,
                           const BitLayout& layout, const std::string& name)
    : growth_(upload(context, packCodes(field.growth, config.size, layout), name + " growth codes")),
      extinction_(upload(context, packCodes(field.extinction, config.size, layout), name + " extinction codes")),
      wind_(upload(context, config.wind.ratesFixed(config.size.y), name + " wind rates")),
      masks_(upload(context, packEventMasks(field, layout), name + " event masks")),
      growthView_(engine::createBufferView(context, growth_, kCaUintTexels, growth_.name())),
      extinctionView_(engine::createBufferView(context, extinction_, kCaUintTexels, extinction_.name())),
      windView_(engine::createBufferView(context, wind_, kCaUintTexels, wind_.name())),
      masksView_(engine::createBufferView(context, masks_, kCaWordTexels, masks_.name())) {}

StateViews createStateViews(engine::GpuContext& context, const engine::Buffer& state) {
  return {engine::createBufferView(context, state, kCaWordTexels, state.name() + " groups"),
          engine::createBufferView(context, state, kCaUintTexels, state.name() + " words")};
}

}  // namespace clouds
