#pragma once
// Pictures of a density field for people: the grid seen from the side
// (looking down +z), each pixel 1 - exp(-k * column density), white cloud on
// a sky-blue background; several of them side by side in one strip.
#include <vector>

#include "engine/platform/png.h"
#include "modules/clouds/sim/grid.h"

namespace cloudsim {

engine::Rgba8Image sideProjection(const clouds::GridSize& size, const std::vector<float>& density, int scale);
engine::Rgba8Image horizontalStrip(const std::vector<engine::Rgba8Image>& tiles, uint32_t gap);

}  // namespace cloudsim
