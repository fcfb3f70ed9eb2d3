#pragma once
// What a cloud's CA step reads besides its state, fixed for the cloud's life:
// the threshold codes, the event masks and the wind rates, in device buffers
// with the texel views CaStepKernel reads them through.
#include <vulkan/vulkan.h>

#include <string>

#include "engine/gpu/buffer.h"
#include "engine/gpu/device_handle.h"
#include "modules/clouds/sim/ca_gpu.h"

namespace engine {
class GpuContext;
}

namespace clouds {

struct BitLayout;

class CaStepInputs {
 public:
  CaStepInputs(engine::GpuContext& context, const CaConfig& config, const ProbabilityField& field, const BitLayout& layout,
               const std::string& name);

  // The step's buffers for state `in` -> `out` (`in` a kCaWordTexels view of the state, CaStatePair::groups).
  CaStepBuffers forStep(VkBufferView in, VkBuffer out) const {
    return {in, out, growthView_.get(), extinctionView_.get(), windView_.get(), masksView_.get()};
  }

 private:
  engine::Buffer growth_, extinction_, wind_, masks_;
  engine::DeviceHandle<VkBufferView> growthView_, extinctionView_, windView_, masksView_;
};

}  // namespace clouds
