#include "modules/clouds/sim/ca_state_buffers.h"

#include <span>

#include "engine/gpu/buffer_view.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/sim/bit_packing.h"
#include "modules/clouds/sim/ca_gpu.h"

namespace clouds {

CaStatePair::CaStatePair(engine::GpuContext& context, const BitLayout& layout, const std::string& name)
    : context_(&context), layout_(layout) {
  constexpr VkBufferUsageFlags kUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  for (uint32_t i = 0; i < 2; ++i) {
    buffers_[i] = engine::Buffer(context, {layout.bytes(), kUsage}, name + " " + std::to_string(i));
    groups_[i] = engine::createBufferView(context, buffers_[i], kCaWordTexels, buffers_[i].name() + " groups");
    words_[i] = engine::createBufferView(context, buffers_[i], kCaUintTexels, buffers_[i].name() + " words");
  }
}

void CaStatePair::upload(const CaState& state) {
  const std::vector<uint32_t> words = packState(state, layout_);
  for (const engine::Buffer& buffer : buffers_) engine::uploadToBuffer(*context_, buffer, std::as_bytes(std::span(words)));
}

}  // namespace clouds
