#include "tools/cloud_bench/code_traffic.h"

#include <stdexcept>
#include <unordered_set>

#include "modules/clouds/sim/ca_cpu.h"
#include "shared/clouds_interface.h"

namespace bench {

namespace shared = clouds::shared;

std::size_t codeBytesRead(const clouds::CaState& state, const clouds::CaConfig& config,
                          const clouds::ProbabilityField& field, const clouds::BitLayout& layout, uint32_t step) {
  if (config.wind.enabled) throw std::logic_error("codeBytesRead: the cloud has wind, which it does not follow");
  const clouds::GridSize& g = config.size;
  const auto& offsets = clouds::neighbourOffsets(config.rule);
  const uint32_t key = shared::caStepKey(config.seed, step), wordKey = shared::caWordKey(key);
  const uint32_t wordsPerRow = shared::caWordsPerRow(g.x);
  // f_act and f_ext of (x, y, z): the OR over its listed neighbours; cells outside are dropped.
  auto neighbourhood = [&](int x, int y, int z, bool& fAct, bool& fExt) {
    fAct = fExt = false;
    for (const clouds::Offset& o : offsets) {
      const int nx = x + o.x, ny = y + o.y, nz = z + o.z;
      if (nx < 0 || ny < 0 || nz < 0 || nx >= int(g.x) || ny >= int(g.y) || nz >= int(g.z)) continue;
      const std::size_t n = g.index(nx, ny, nz);
      fAct = fAct || state.act[n];
      fExt = fExt || state.ext[n];
    }
  };
  std::unordered_set<std::size_t> growthLines, extinctionLines;
  for (uint32_t z = 0; z < g.z; ++z)
    for (uint32_t y = 0; y < g.y; ++y)
      for (uint32_t w = 0; w < wordsPerRow; ++w) {
        // The word's planes, then its need masks as ca_step.comp computes them.
        uint32_t hum = 0, act = 0, cld = 0, ext = 0, fAct = 0, fExt = 0, growthMask = 0, extinctionMask = 0;
        for (uint32_t bit = 0; bit < 32 && w * 32 + bit < g.x; ++bit) {
          const uint32_t x = w * 32 + bit, one = 1u << bit;
          const std::size_t v = g.index(x, y, z);
          if (state.hum[v]) hum |= one;
          if (state.act[v]) act |= one;
          if (state.cld[v]) cld |= one;
          if (state.ext[v]) ext |= one;
          bool nearAct, nearExt;
          neighbourhood(int(x), int(y), int(z), nearAct, nearExt);
          if (nearAct) fAct |= one;
          if (nearExt) fExt |= one;
          if (field.growth[v] != 0) growthMask |= one;
          if (field.extinction[v] != 0) extinctionMask |= one;
        }
        const uint32_t needAct = field.actUnit != 0 ? shared::caNeedAct(hum, act, fAct, growthMask) : 0;
        const uint32_t needHum = field.humUnit != 0 ? shared::caNeedHum(hum, act, growthMask) : 0;
        const uint32_t needExt = field.extUnit != 0 ? shared::caNeedExt(cld, ext, fExt, extinctionMask) : 0;
        const uint32_t word = (z * g.y + y) * wordsPerRow + w;
        const uint32_t growthCandidates = shared::caCandidates(needAct, wordKey, word, shared::kStreamAct, field.actLevels()) |
                                          shared::caCandidates(needHum, wordKey, word, shared::kStreamHum, field.humLevels());
        const uint32_t extinctionCandidates = shared::caCandidates(needExt, wordKey, word, shared::kStreamExt, field.extLevels());
        // Byte `bit` of the word's 32-byte block of codes (packCodes).
        const std::size_t block = layout.wordIndex(w * 32, z * g.y + y) * 32;
        for (uint32_t bit = 0; bit < 32; ++bit) {
          if (growthCandidates & (1u << bit)) growthLines.insert((block + bit) / 64);
          if (extinctionCandidates & (1u << bit)) extinctionLines.insert((block + bit) / 64);
        }
      }
  return (growthLines.size() + extinctionLines.size()) * 64;
}

}  // namespace bench
