#include "modules/clouds/sim/grid.h"

#include <bit>

#include "shared/clouds_interface.h"

namespace clouds {

BitLayout BitLayout::of(const GridSize& size, uint32_t extinctionDelay) {
  BitLayout layout;
  const uint32_t words = (size.x + 31) / 32;
  layout.wordsPerRow = (words + shared::kWordsPerGroup - 1) / shared::kWordsPerGroup * shared::kWordsPerGroup;
  layout.rowsPerPlane = size.y * size.z + 1;
  layout.wordsPerPlane = layout.wordsPerRow * layout.rowsPerPlane;
  layout.timerBits = static_cast<uint32_t>(std::bit_width(extinctionDelay));
  layout.planes = 4 + layout.timerBits;
  return layout;
}

}  // namespace clouds
