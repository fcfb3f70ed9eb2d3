#include "engine/gpu/gpu_timer.h"

#include <algorithm>
#include <cstdio>

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"

namespace engine {

GpuTimer::GpuTimer(GpuContext& context, uint32_t maxScopes) : context_(context), capacity_(std::max(maxScopes, 1u)) {
  validBits_ = context.timestampValidBits();
  nanosecondsPerTick_ = context.limits().timestampPeriod;
  if (supported()) createPool();
}

void GpuTimer::createPool() {
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2 * capacity_;
  VkQueryPool pool;
  VK_CHECK(context_.vk().CreateQueryPool(context_.device(), &info, context_.allocator(), &pool));
  pool_ = DeviceHandle<VkQueryPool>(context_.device(), pool, context_.vk().DestroyQueryPool, context_.allocator());
}

void GpuTimer::reset(VkCommandBuffer cmd) {
  if (!supported()) return;
  if (untimed_ > 0) {  // the last frame did not fit: the queries of that finished frame are no longer needed
    while (capacity_ < names_.size() + untimed_) capacity_ *= 2;
    createPool();
  }
  names_.clear();
  untimed_ = 0;
  context_.vk().CmdResetQueryPool(cmd, pool_.get(), 0, 2 * capacity_);
}

uint32_t GpuTimer::begin(VkCommandBuffer cmd, std::string name) {
  const auto scope = static_cast<uint32_t>(names_.size());
  if (!supported()) return UINT32_MAX;
  if (scope >= capacity_) {
    ++untimed_;
    return UINT32_MAX;
  }
  names_.push_back(std::move(name));
  context_.vk().CmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_.get(), 2 * scope);
  return scope;
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t scope) {
  if (scope == UINT32_MAX) return;
  context_.vk().CmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_.get(), 2 * scope + 1);
}

std::vector<ScopeTime> GpuTimer::collect() {
  std::vector<ScopeTime> times;
  if (names_.empty()) return times;
  std::vector<uint64_t> ticks(2 * names_.size());
  VK_CHECK(context_.vk().GetQueryPoolResults(context_.device(), pool_.get(), 0, static_cast<uint32_t>(ticks.size()),
                                 ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  const uint64_t mask = validBits_ >= 64 ? ~0ull : (1ull << validBits_) - 1;
  for (size_t i = 0; i < names_.size(); ++i) {
    const uint64_t elapsed = ((ticks[2 * i + 1] & mask) - (ticks[2 * i] & mask)) & mask;
    times.push_back({names_[i], static_cast<double>(elapsed) * nanosecondsPerTick_ * 1e-6});
  }
  return times;
}

void TimingStats::add(const std::vector<ScopeTime>& frame) {
  for (const ScopeTime& scope : frame) {
    auto [it, inserted] = entries_.try_emplace(scope.name);
    if (inserted) order_.push_back(scope.name);
    Entry& entry = it->second;
    entry.sum += scope.milliseconds;
    entry.min = std::min(entry.min, scope.milliseconds);
    entry.max = std::max(entry.max, scope.milliseconds);
    ++entry.count;
  }
}

std::string TimingStats::table() const {
  std::string text = "pass                      mean ms    min ms    max ms  frames\n";
  char row[160];
  for (const std::string& name : order_) {
    const Entry& e = entries_.at(name);
    std::snprintf(row, sizeof(row), "%-24s %8.3f  %8.3f  %8.3f  %6d\n", name.c_str(), e.sum / e.count, e.min, e.max,
                  e.count);
    text += row;
  }
  return text;
}

}  // namespace engine
