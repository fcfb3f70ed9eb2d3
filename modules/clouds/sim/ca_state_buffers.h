#pragma once
// The ping-pong pair of CA state buffers (BitLayout::bytes() each) and the
// texel views the kernels read them through: by groups of four words
// (kCaWordTexels) in the step, by words (kCaUintTexels) in the density kernels.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "engine/gpu/buffer.h"
#include "engine/gpu/device_handle.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/grid.h"

namespace engine {
class GpuContext;
}

namespace clouds {

class CaStatePair {
 public:
  CaStatePair(engine::GpuContext& context, const BitLayout& layout, const std::string& name);

  // Into both buffers: the steps never write the planes' trailing zero rows,
  // so those must start zero in the buffer that becomes the input next.
  void upload(const CaState& state);

  const engine::Buffer& buffer(uint32_t i) const { return buffers_[i]; }
  VkBufferView groups(uint32_t i) const { return groups_[i].get(); }
  VkBufferView words(uint32_t i) const { return words_[i].get(); }

 private:
  engine::GpuContext* context_;
  BitLayout layout_;
  engine::Buffer buffers_[2];
  engine::DeviceHandle<VkBufferView> groups_[2], words_[2];
};

}  // namespace clouds
