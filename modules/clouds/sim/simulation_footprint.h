#pragma once
// What a simulation will hold on the device, known from its settings alone:
// checked before the seconds of CPU work (probability field, start state)
// and the first allocation, so a grid the device cannot hold is refused at
// once, with the limit it exceeds in the message.
#include <cstddef>

#include "engine/gpu/context.h"
#include "modules/clouds/sim/cloud_simulation.h"

namespace clouds {

// Its largest allocations: the rest (step inputs, supports, light volume) is
// smaller, and found by the allocator if it is what does not fit.
struct SimulationFootprint {
  std::size_t stateBytes = 0;       // each of the two CA state buffers
  std::size_t pairBufferBytes = 0;  // the density pairs' upload buffer
  std::size_t pairImageBytes = 0;   // the density pairs' 3D image

  std::size_t total() const { return 2 * stateBytes + pairBufferBytes + pairImageBytes; }
};

SimulationFootprint footprintOf(const SimulationSettings& settings);

// InputError naming the grid, what it needs and the device's limit when a
// storage buffer would exceed maxStorageBufferRange or the whole would not
// fit in what the device-local heap has left.
void checkDeviceHolds(const engine::GpuContext& context, const SimulationSettings& settings);

}  // namespace clouds
