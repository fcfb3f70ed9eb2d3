#include "modules/clouds/sim/ca_cpu.h"

#include "shared/clouds_interface.h"

namespace clouds {

const std::vector<Offset>& neighbourOffsets(NeighbourRule rule) {
  // Paper (i, j, k) = engine (x, z, y).
  static const std::vector<Offset> dobashi = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {0, -1, 0},
                                              {2, 0, 0}, {-2, 0, 0}, {0, 0, 2}, {0, 0, -2}, {0, -2, 0}};
  static const std::vector<Offset> dobashiWind = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}};
  static const std::vector<Offset> fan2014 = {{1, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  switch (rule) {
    case NeighbourRule::Dobashi:
      return dobashi;
    case NeighbourRule::DobashiWind:
      return dobashiWind;
    case NeighbourRule::Fan2014:
      return fan2014;
  }
  return fan2014;
}

CpuAutomaton::CpuAutomaton(const CaConfig& config, const ProbabilityField& field)
    : config_(config), field_(field), windRates_(config.wind.ratesFixed(config.size.y)) {}

void CpuAutomaton::step(const CaState& in, CaState& out, uint32_t step) const {
  const GridSize& g = config_.size;
  const std::vector<Offset>& offsets = neighbourOffsets(config_.rule);
  const uint32_t key = shared::caStepKey(config_.seed, step), wordKey = shared::caWordKey(key);
  const uint32_t wordsPerRow = shared::caWordsPerRow(g.x);
  const uint32_t actLevels = field_.actLevels(), humLevels = field_.humLevels(), extLevels = field_.extLevels();
  const uint32_t delay = config_.extinctionDelay;

  // Advection first: layer y moves by shift[y] cells along +z this step.
  std::vector<uint32_t> shift(g.y);
  for (uint32_t y = 0; y < g.y; ++y) shift[y] = shared::caWindShift(windRates_[y], step);
  // Index of the pre-step cell that lands on (x, y, z), or -1 for inflowing empty air.
  auto source = [&](int x, int y, int z) -> long {
    if (x < 0 || y < 0 || z < 0 || x >= int(g.x) || y >= int(g.y) || z >= int(g.z)) return -1;  // terms outside are dropped
    const int from = z - static_cast<int>(shift[y]);
    return from < 0 ? -1 : static_cast<long>(g.index(x, y, from));
  };

  for (int z = 0; z < int(g.z); ++z)
    for (int y = 0; y < int(g.y); ++y)
      for (int x = 0; x < int(g.x); ++x) {
        const uint32_t v = g.index(x, y, z);
        const long s = source(x, y, z);
        const bool hum = s >= 0 && in.hum[s], act = s >= 0 && in.act[s];
        const bool cld = s >= 0 && in.cld[s], ext = s >= 0 && in.ext[s];
        const uint8_t timer = s >= 0 ? in.timer[s] : 0;
        bool fAct = false, fExt = false;
        for (const Offset& o : offsets) {
          const long n = source(x + o.x, y + o.y, z + o.z);
          if (n < 0) continue;
          fAct = fAct || in.act[n];
          fExt = fExt || in.ext[n];
        }
        // The voxel's bit in its 32-voxel word, the words numbered row by row.
        const uint32_t word = (uint32_t(z) * g.y + uint32_t(y)) * wordsPerRow + uint32_t(x) / 32u, bit = x % 32;
        auto fires = [&](uint32_t stream, uint32_t levels, uint32_t threshold) {
          return shared::caVoxelFires(key, wordKey, word, bit, v, stream, levels, threshold);
        };
        const bool rAct = fires(shared::kStreamAct, actLevels, field_.actThreshold(v));
        const bool rHum = fires(shared::kStreamHum, humLevels, field_.humThreshold(v));
        const bool rExt = fires(shared::kStreamExt, extLevels, field_.extThreshold(v));
        // T_ext = 0 is exactly eq. 8; otherwise an ext event starts a countdown
        // and cld drops when it reaches 1, T_ext steps later than eq. 8 would.
        const bool dissolve = delay == 0 ? ext : timer == 1;
        out.act[v] = !act && hum && (fAct || rAct);          // eq. 1
        out.hum[v] = (hum && !act) || rHum;                   // eq. 3
        out.ext[v] = !ext && cld && (fExt || rExt);           // eq. 7
        out.cld[v] = (cld || act) && !dissolve;               // eqs. 2, 8
        out.timer[v] = delay == 0 ? 0 : ext && timer == 0 ? static_cast<uint8_t>(delay) : timer > 0 ? timer - 1 : 0;
      }
}

}  // namespace clouds
