#include "modules/clouds/sim/ca_inputs.h"

#include "engine/gpu/buffer_view.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/sim/bit_packing.h"

namespace clouds {

CaStepInputs::CaStepInputs(engine::GpuContext& context, const CaConfig& config, const ProbabilityField& field,
                           const BitLayout& layout, const std::string& name)
    : growth_(engine::createStorageBuffer(context, packCodes(field.growth, config.size, layout), name + " growth codes")),
      extinction_(engine::createStorageBuffer(context, packCodes(field.extinction, config.size, layout), name + " extinction codes")),
      wind_(engine::createStorageBuffer(context, config.wind.ratesFixed(config.size.y), name + " wind rates")),
      masks_(engine::createStorageBuffer(context, packEventMasks(field, layout), name + " event masks")),
      growthView_(engine::createBufferView(context, growth_, kCaUintTexels, growth_.name() + " texels")),
      extinctionView_(engine::createBufferView(context, extinction_, kCaUintTexels, extinction_.name() + " texels")),
      windView_(engine::createBufferView(context, wind_, kCaUintTexels, wind_.name() + " texels")),
      masksView_(engine::createBufferView(context, masks_, kCaWordTexels, masks_.name() + " texels")) {}

}  // namespace clouds
