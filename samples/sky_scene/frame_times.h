#pragma once
// sky_scene --frame-times: each frame's GPU time per pass as CSV. The summary table gives a pass's mean and extremes
// only; a slow frame's cause is what that frame carried (a CA step, a light update's share, the host's own passes).
#include <cstdint>
#include <filesystem>
#include <map>
#include <vector>

#include "engine/gpu/gpu_timer.h"

namespace sky_scene {

class FrameTimesLog {
 public:
  // Frame `frame`'s timer scopes: the host's (the engine's timer) and the clouds module's by kind
  // (vkclouds::Context::lastFrameTimes), which arrive at different times; the last given for a frame counts.
  void addHost(uint64_t frame, const std::vector<engine::ScopeTime>& scopes) { host_[frame] = scopes; }
  void addClouds(uint64_t frame, const std::vector<engine::ScopeTime>& scopes) { clouds_[frame] = scopes; }
  // The frames that have both, in order.
  std::size_t frames() const;
  // A header ("frame", then every scope in the order first seen, the module's as "clouds/NAME") and a row for each
  // frame that has both, in milliseconds, 0 where a scope did not run (a scope twice in a frame adds up). Throws
  // engine::InputError naming the file if it cannot be written.
  void write(const std::filesystem::path& file) const;

 private:
  std::map<uint64_t, std::vector<engine::ScopeTime>> host_, clouds_;
};

}  // namespace sky_scene
