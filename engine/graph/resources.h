#pragma once
// What the render graph knows about resources: handles, imported resources
// and the synchronization state that follows a resource across passes and
// frames.
#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/graph/access.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"

namespace engine {

// A versioned reference to a graph resource. write() returns the next
// version; using an older one afterwards is an error (a stale handle).
struct ImageHandle {
  uint32_t index = UINT32_MAX;
  uint32_t version = 0;
  bool valid() const { return index != UINT32_MAX; }
};
struct BufferHandle {
  uint32_t index = UINT32_MAX;
  uint32_t version = 0;
  bool valid() const { return index != UINT32_MAX; }
};

// An imported buffer's handle and the texel view (engine/gpu/buffer_view.h) a
// pass reads it through, as one value: what the graph orders and what the
// shader binds cannot part.
struct TexelBufferHandle {
  BufferHandle buffer;
  VkBufferView view = VK_NULL_HANDLE;
};

// Where a resource's last accesses left it; the graph emits the barriers
// that take it from here to the next access and records the new state.
struct ResourceState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 writeStages = 0;  // stages of the last write or layout transition
  VkAccessFlags2 writeAccesses = 0;       // writes not yet made available
  VkPipelineStageFlags2 readStages = 0;   // stages that read since the last write
  VkPipelineStageFlags2 visibleStages = 0;  // stages the last write was made visible to
  VkAccessFlags2 visibleAccesses = 0;

  bool operator==(const ResourceState&) const = default;
};

// How an owner outside the graph (a host engine) uses an image after the
// graph's last pass: the layout it expects and the stages and accesses that
// come next. The graph's final barrier makes its writes visible to them.
struct ExternalState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkAccessFlags2 accesses = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
};

// A resource that lives outside the graph (persistent simulation state, the
// swapchain image, a readback buffer). The graph reads and updates `state`,
// which the owner keeps alive across frames.
struct ImportedImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  ImageDesc desc;  // its usage must cover every access a pass declares
  ResourceState* state = nullptr;
  // When set, the graph leaves the image in this access after the last pass
  // (e.g. Access::Present for a swapchain image).
  bool hasFinalAccess = false;
  Access finalAccess = Access::Present;
  // When set (and hasFinalAccess is not), the last barrier hands the image
  // back in `handOff`, whether or not a pass used it.
  bool hasHandOff = false;
  ExternalState handOff;
};

struct ImportedBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  BufferDesc desc;
  ResourceState* state = nullptr;
  bool hasFinalAccess = false;  // e.g. Access::HostRead for a readback buffer
  Access finalAccess = Access::HostRead;
};

inline ImportedImage importOf(const Image& image, ResourceState& state) {
  return {image.get(), image.view(), image.desc(), &state, false, Access::Present};
}
inline ImportedBuffer importOf(const Buffer& buffer, ResourceState& state) {
  return {buffer.get(), buffer.desc(), &state, false, Access::HostRead};
}

enum class LoadOp { Load, Clear, DontCare };

}  // namespace engine
