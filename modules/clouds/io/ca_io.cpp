#include "modules/clouds/io/ca_io.h"

#include <cmath>
#include <cstring>

#include "engine/core/input_error.h"
#include "engine/scene/npy.h"

namespace clouds {
namespace {
// A static density of at most 4 GiB (1024^3 float32).
constexpr std::size_t kMaxDensityBytes = std::size_t{1} << 32;
}  // namespace

void saveState(const std::filesystem::path& file, const CaState& state) {
  engine::NpyArray array{"|u1", {state.size.z, state.size.y, state.size.x, 5}, {}};
  array.data.resize(state.size.voxels() * 5);
  for (std::size_t v = 0; v < state.size.voxels(); ++v) {
    const uint8_t channels[5] = {state.hum[v], state.act[v], state.cld[v], state.ext[v], state.timer[v]};
    std::memcpy(&array.data[v * 5], channels, 5);
  }
  engine::writeNpy(file, array);
}

CaState loadState(const std::filesystem::path& file, const GridSize& expected, uint32_t maxTimer) {
  const engine::NpyArray array = engine::readNpy(file);  // no more than the file holds (a wrong shape is named below)
  const std::string name = "'" + file.string() + "'";
  const std::vector<std::size_t> wanted = {expected.z, expected.y, expected.x, 5};
  if (array.dtype != "|u1" && array.dtype != "<u1") throw engine::InputError(name + ": state must be uint8");
  if (array.shape != wanted) {
    std::string got;
    for (std::size_t d : array.shape) got += std::to_string(d) + " ";
    throw engine::InputError(name + ": state shape is (" + got + ") but the grid " + expected.text() +
                             " needs (Z, Y, X, 5) = (" + std::to_string(expected.z) + ", " + std::to_string(expected.y) +
                             ", " + std::to_string(expected.x) + ", 5)");
  }
  CaState state(expected);
  for (std::size_t v = 0; v < expected.voxels(); ++v) {
    const auto* c = reinterpret_cast<const uint8_t*>(&array.data[v * 5]);
    for (int k = 0; k < 4; ++k)
      if (c[k] > 1)
        throw engine::InputError(name + ": voxel " + std::to_string(v) + " channel " + std::to_string(k) +
                                 " is " + std::to_string(c[k]) + "; hum, act, cld and ext must be 0 or 1");
    if (c[4] > maxTimer)
      throw engine::InputError(name + ": voxel " + std::to_string(v) + " has ext_timer " + std::to_string(c[4]) +
                               " above t_ext = " + std::to_string(maxTimer));
    state.hum[v] = c[0];
    state.act[v] = c[1];
    state.cld[v] = c[2];
    state.ext[v] = c[3];
    state.timer[v] = c[4];
  }
  return state;
}

void saveDensity(const std::filesystem::path& file, const GridSize& size, const std::vector<float>& density) {
  engine::writeNpyFloats(file, {size.z, size.y, size.x}, density);
}

std::vector<float> loadDensity(const std::filesystem::path& file, GridSize& size) {
  const engine::NpyArray array = engine::readNpy(file, kMaxDensityBytes);
  const std::string name = "'" + file.string() + "'";
  if (array.dtype != "<f4") throw engine::InputError(name + ": density must be float32");
  if (array.shape.size() != 3 || array.elements() == 0)
    throw engine::InputError(name + ": density must have shape (Z, Y, X)");
  for (std::size_t d : array.shape)
    if (d > 4096) throw engine::InputError(name + ": density axis of " + std::to_string(d) + " exceeds 4096");
  size = {static_cast<uint32_t>(array.shape[2]), static_cast<uint32_t>(array.shape[1]), static_cast<uint32_t>(array.shape[0])};
  std::vector<float> density(array.elements());
  std::memcpy(density.data(), array.data.data(), array.data.size());
  for (std::size_t v = 0; v < density.size(); ++v)
    if (!std::isfinite(density[v]) || density[v] < 0.0f || density[v] > 1.0f)
      throw engine::InputError(name + ": density at voxel " + std::to_string(v) + " is " + std::to_string(density[v]) +
                               ", expected a value in [0, 1]");
  return density;
}

}  // namespace clouds
