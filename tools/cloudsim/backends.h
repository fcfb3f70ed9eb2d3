#pragma once
// cloudsim's two ways of stepping a cloud: the GPU module and the CPU oracle.
#include <memory>
#include <vector>

#include "modules/clouds/sim/cloud_simulation.h"

namespace cloudsim {

class Backend {
 public:
  virtual ~Backend() = default;
  virtual void step(uint32_t count) = 0;
  virtual clouds::CaState state() = 0;
  // The density of the current state (smoothed, no temporal blend).
  virtual std::vector<float> density() = 0;
  // At the end of the run: prints what its checks found (validation) and returns the exit code they call for.
  virtual int finish() { return 0; }
};

// Both start from `initial`, or from initialState(settings.ca) when null.
std::unique_ptr<Backend> makeCpuBackend(const clouds::SimulationSettings& settings, const clouds::CaState* initial);
std::unique_ptr<Backend> makeGpuBackend(const clouds::SimulationSettings& settings, const clouds::CaState* initial,
                                        const std::string& device, bool validation);

}  // namespace cloudsim
