#include "modules/clouds/sim/bit_packing.h"

#include <stdexcept>

#include "shared/clouds_interface.h"

namespace clouds {
namespace {

std::size_t wordIndex(const GridSize& size, const BitLayout& layout, uint32_t x, uint32_t y, uint32_t z) {
  return layout.wordIndex(x, z * size.y + y);
}

}  // namespace

std::vector<uint32_t> packState(const CaState& state, const BitLayout& layout) {
  const GridSize& g = state.size;
  std::vector<uint32_t> words(layout.words(), 0u);
  const std::vector<uint8_t>* flags[4] = {&state.hum, &state.act, &state.cld, &state.ext};
  for (uint32_t z = 0; z < g.z; ++z)
    for (uint32_t y = 0; y < g.y; ++y)
      for (uint32_t x = 0; x < g.x; ++x) {
        const std::size_t v = g.index(x, y, z), w = wordIndex(g, layout, x, y, z);
        const uint32_t bit = 1u << (x % 32);
        for (uint32_t p = 0; p < 4; ++p)
          if ((*flags[p])[v]) words[p * layout.wordsPerPlane + w] |= bit;
        for (uint32_t b = 0; b < layout.timerBits; ++b)
          if ((state.timer[v] >> b) & 1u) words[(shared::kPlaneTimer0 + b) * layout.wordsPerPlane + w] |= bit;
      }
  return words;
}

CaState unpackState(std::span<const uint32_t> words, const GridSize& size, const BitLayout& layout) {
  if (words.size() < layout.words()) throw std::invalid_argument("unpackState: too few words");
  CaState state(size);
  std::vector<uint8_t>* flags[4] = {&state.hum, &state.act, &state.cld, &state.ext};
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        const std::size_t v = size.index(x, y, z), w = wordIndex(size, layout, x, y, z);
        const uint32_t shift = x % 32;
        for (uint32_t p = 0; p < 4; ++p) (*flags[p])[v] = (words[p * layout.wordsPerPlane + w] >> shift) & 1u;
        uint32_t timer = 0;
        for (uint32_t b = 0; b < layout.timerBits; ++b)
          timer |= ((words[(shared::kPlaneTimer0 + b) * layout.wordsPerPlane + w] >> shift) & 1u) << b;
        state.timer[v] = static_cast<uint8_t>(timer);
      }
  return state;
}

std::vector<uint32_t> packEventMasks(const ProbabilityField& field, const BitLayout& layout) {
  const GridSize& g = field.size;
  std::vector<uint32_t> words(std::size_t{layout.wordsPerPlane} * 2, 0u);
  for (uint32_t z = 0; z < g.z; ++z)
    for (uint32_t y = 0; y < g.y; ++y)
      for (uint32_t x = 0; x < g.x; ++x) {
        const std::size_t v = g.index(x, y, z), w = wordIndex(g, layout, x, y, z);
        const uint32_t bit = 1u << (x % 32);
        if (field.growth[v]) words[w] |= bit;
        if (field.extinction[v]) words[layout.wordsPerPlane + w] |= bit;
      }
  return words;
}

std::vector<uint32_t> packCodes(const std::vector<uint8_t>& codes, const GridSize& size, const BitLayout& layout) {
  std::vector<uint32_t> words(std::size_t{layout.wordsPerPlane} * 8, 0u);  // 32 bytes per state word
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        const std::size_t byte = wordIndex(size, layout, x, y, z) * 32 + x % 32;
        words[byte / 4] |= uint32_t{codes[size.index(x, y, z)]} << (8 * (byte % 4));
      }
  return words;
}

}  // namespace clouds
