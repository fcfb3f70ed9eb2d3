#pragma once
// Simulation state and density as .npy: state uint8 (Z, Y, X, 5) with
// channels [hum, act, cld, ext, ext_timer]; density float32 (Z, Y, X).
#include <filesystem>
#include <vector>

#include "modules/clouds/sim/ca_state.h"

namespace clouds {

void saveState(const std::filesystem::path& file, const CaState& state);
// Throws engine::InputError when the file's shape, dtype or values do not fit
// (`expected` is the grid the caller simulates; timers must stay <= maxTimer).
CaState loadState(const std::filesystem::path& file, const GridSize& expected, uint32_t maxTimer);

void saveDensity(const std::filesystem::path& file, const GridSize& size, const std::vector<float>& density);
// Returns the density and its grid size, read from the array's shape.
std::vector<float> loadDensity(const std::filesystem::path& file, GridSize& size);

}  // namespace clouds
