#include "samples/cloud_bench/code_traffic.h"

#include <stdexcept>
#include <unordered_set>

#include "modules/clouds/sim/ca_cpu.h"
#include "shared/clouds_interface.h"

namespace bench {

std::size_t codeBytesRead(const clouds::CaState& state, const clouds::CaConfig& config,
                          const clouds::ProbabilityField& field, const clouds::BitLayout& layout, uint32_t step) {
  if (config.wind.enabled) throw std::logic_error("codeBytesRead: the cloud has wind, which it does not follow");
  const clouds::GridSize& g = config.size;
  const auto& offsets = clouds::neighbourOffsets(config.rule);
  const uint32_t key = clouds::shared::caStepKey(config.seed, step), wordKey = clouds::shared::caWordKey(key);
  const uint32_t wordsPerRow = clouds::shared::caWordsPerRow(g.x);
  // Whether any listed neighbour of (x, y, z) has its bit set in `plane`; cells outside are dropped.
  auto neighbourSet = [&](const std::vector<uint8_t>& plane, int x, int y, int z) {
    for (const clouds::Offset& o : offsets) {
      const int nx = x + o.x, ny = y + o.y, nz = z + o.z;
      if (nx < 0 || ny < 0 || nz < 0 || nx >= int(g.x) || ny >= int(g.y) || nz >= int(g.z)) continue;
      if (plane[g.index(nx, ny, nz)]) return true;
    }
    return false;
  };
  std::unordered_set<std::size_t> growthLines, extinctionLines;
  for (uint32_t z = 0; z < g.z; ++z)
    for (uint32_t y = 0; y < g.y; ++y)
      for (uint32_t w = 0; w < wordsPerRow; ++w) {
        // The need masks of ca_step.comp for this word.
        uint32_t needAct = 0, needHum = 0, needExt = 0;
        for (uint32_t bit = 0; bit < 32 && w * 32 + bit < g.x; ++bit) {
          const uint32_t x = w * 32 + bit;
          const std::size_t v = g.index(x, y, z);
          const bool grows = field.growth[v] != 0, extinguishes = field.extinction[v] != 0;
          const bool hum = state.hum[v], act = state.act[v];
          if (grows && field.actUnit != 0 && !act && hum && !neighbourSet(state.act, int(x), int(y), int(z))) needAct |= 1u << bit;
          if (grows && field.humUnit != 0 && !(hum && !act)) needHum |= 1u << bit;
          if (extinguishes && field.extUnit != 0 && !state.ext[v] && state.cld[v] && !neighbourSet(state.ext, int(x), int(y), int(z)))
            needExt |= 1u << bit;
        }
        const uint32_t word = (z * g.y + y) * wordsPerRow + w;
        using clouds::shared::caCandidates;
        const uint32_t growthCandidates = caCandidates(needAct, wordKey, word, clouds::shared::kStreamAct, field.actLevels()) |
                                          caCandidates(needHum, wordKey, word, clouds::shared::kStreamHum, field.humLevels());
        const uint32_t extinctionCandidates = caCandidates(needExt, wordKey, word, clouds::shared::kStreamExt, field.extLevels());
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
