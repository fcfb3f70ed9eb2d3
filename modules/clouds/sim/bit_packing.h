#pragma once
// Between the CPU's byte-per-voxel state and the GPU's bit planes.
#include <cstdint>
#include <span>
#include <vector>

#include "modules/clouds/sim/ca_state.h"

namespace clouds {

std::vector<uint32_t> packState(const CaState& state, const BitLayout& layout);
CaState unpackState(std::span<const uint32_t> words, const GridSize& size, const BitLayout& layout);
// One byte per voxel laid out word by word (32 bytes, 8 uint texels, per
// padded state word): a candidate fetches the uint holding its byte.
std::vector<uint32_t> packCodes(const std::vector<uint8_t>& codes, const GridSize& size, const BitLayout& layout);
// Two bit planes, growth code != 0 and extinction code != 0: where random
// events can happen at all. The step skips hashing (and code loads) elsewhere.
std::vector<uint32_t> packEventMasks(const ProbabilityField& field, const BitLayout& layout);

}  // namespace clouds
