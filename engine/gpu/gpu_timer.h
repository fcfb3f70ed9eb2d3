#pragma once
// GPU timestamps around named scopes (one pair per render-graph pass).
#include <vulkan/vulkan.h>

#include <map>
#include <string>
#include <vector>

#include "engine/gpu/device_handle.h"

namespace engine {

class GpuContext;

struct ScopeTime {
  std::string name;
  double milliseconds = 0.0;
};

class GpuTimer {
 public:
  GpuTimer(GpuContext& context, uint32_t maxScopes);

  bool supported() const { return validBits_ != 0; }
  // Starts a frame's worth of scopes; call first in the command buffer, once
  // the timer's last frame finished. When that frame had more scopes than the
  // capacity, the capacity grows to fit them first (a new query pool).
  void reset(VkCommandBuffer cmd);
  // Returns the scope index to close with end(); scopes past the capacity are
  // not timed this frame (untimed() counts them) but fit from the next.
  uint32_t begin(VkCommandBuffer cmd, std::string name);
  void end(VkCommandBuffer cmd, uint32_t scope);
  // Reads the scopes of the last recorded frame; call after its fence signalled.
  std::vector<ScopeTime> collect();
  uint32_t untimed() const { return untimed_; }  // scopes of the last frame past the capacity

 private:
  void createPool();

  GpuContext& context_;
  uint32_t capacity_;
  uint32_t validBits_ = 0;
  double nanosecondsPerTick_ = 1.0;
  DeviceHandle<VkQueryPool> pool_;
  std::vector<std::string> names_;
  uint32_t untimed_ = 0;
};

// Accumulates per-scope times over many frames for a summary at exit.
class TimingStats {
 public:
  void add(const std::vector<ScopeTime>& frame);
  // "pass  mean  min  max  frames" rows in first-seen order.
  std::string table() const;

 private:
  struct Entry {
    double sum = 0, min = 1e300, max = 0;
    int count = 0;
  };
  std::vector<std::string> order_;
  std::map<std::string, Entry> entries_;
};

}  // namespace engine
