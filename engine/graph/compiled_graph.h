#pragma once
// The output of RenderGraph::compile(): plain data, inspected by the unit
// tests and consumed by execute().
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "engine/graph/resources.h"

namespace engine {

struct GraphBarrier {
  uint32_t resource = 0;  // logical resource index
  bool image = true;
  VkPipelineStageFlags2 srcStages = 0;
  VkAccessFlags2 srcAccesses = 0;
  VkPipelineStageFlags2 dstStages = 0;
  VkAccessFlags2 dstAccesses = 0;
  VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
};

struct CompiledPass {
  uint32_t pass = 0;                    // index in declaration order
  std::vector<GraphBarrier> barriers;  // recorded just before the pass
};

struct Lifetime {
  uint32_t first = UINT32_MAX;  // position in CompiledGraph::passes
  uint32_t last = 0;
  bool used() const { return first != UINT32_MAX; }
};

// Transient memory: one image or buffer, reused by every resource assigned to it.
struct TransientSlot {
  bool image = true;
  ImageDesc imageDesc;  // usage is the union of the tenants' accesses
  BufferDesc bufferDesc;
};

struct CompiledGraph {
  std::vector<CompiledPass> passes;          // kept passes, in execution order
  std::vector<uint32_t> culled;              // passes nobody needed
  std::vector<GraphBarrier> finalBarriers;   // after the last pass (imported final accesses)
  std::vector<Lifetime> lifetimes;           // per resource
  // Per resource: the transient slot it lives in (resources whose lifetimes
  // do not overlap share a slot), or UINT32_MAX for imported/unused ones.
  std::vector<uint32_t> slots;
  std::vector<TransientSlot> transientSlots;
  std::vector<ResourceState> finalStates;    // per resource, after the frame
};

}  // namespace engine
