#include "modules/clouds/sim/simulation_footprint.h"

#include <string>

#include "engine/core/input_error.h"
#include "modules/clouds/sim/density_gpu.h"
#include "modules/clouds/sim/grid.h"

namespace clouds {


SimulationFootprint footprintOf(const SimulationSettings& settings) {
  const GridSize& size = settings.ca.size;
  SimulationFootprint footprint;
  footprint.stateBytes = BitLayout::of(size, settings.ca.extinctionDelay).bytes();
  footprint.pairBufferBytes = pairBufferBytes(size, settings.densityPrecision);
  footprint.pairImageBytes = size.voxels() * pairBytes(settings.densityPrecision);
  return footprint;
}

void checkDeviceHolds(const engine::GpuContext& context, const SimulationSettings& settings) {
  const SimulationFootprint footprint = footprintOf(settings);
  const std::string grid = "a " + settings.ca.size.text() + " simulation";
  const std::size_t storageLimit = context.limits().maxStorageBufferRange;
  auto checkBuffer = [&](std::size_t bytes, const char* what) {
    if (bytes <= storageLimit) return;
    const engine::SizesApart sizes = engine::mebibytesApart(bytes, storageLimit);
    throw engine::InputError(grid + " needs " + sizes.first + " for its " + what + " buffer; the device's storage " +
                             "buffers hold at most " + sizes.second + " (maxStorageBufferRange)");
  };
  checkBuffer(footprint.stateBytes, "CA state");
  checkBuffer(footprint.pairBufferBytes, "density");
  const std::size_t left = context.memory().deviceLocalBytesLeft();
  if (footprint.total() <= left) return;
  const engine::SizesApart sizes = engine::mebibytesApart(footprint.total(), left);
  throw engine::InputError(grid + " needs at least " + sizes.first + " of device memory; the device has " + sizes.second + " left");
}

}  // namespace clouds
