#pragma once
// How a pass touches a resource. One table maps each access to its
// synchronization2 stage and access masks, its image layout and the usage
// flags the resource needs; barriers are derived from it and nothing else.
#include <vulkan/vulkan.h>

#include <cstdint>

namespace engine {

enum class Access : uint8_t {
  ComputeStorageRead,
  ComputeStorageWrite,
  ComputeStorageReadWrite,
  ComputeSampled,
  FragmentSampled,
  FragmentStorageRead,
  ColorAttachment,      // written; blending or LoadOp::Load also read it
  DepthAttachment,      // depth test and write
  DepthAttachmentRead,  // depth test without writes
  TransferSrc,
  TransferDst,
  Present,
  HostRead,
  // A buffer read through a uniform texel view and written with storage
  // writes in one compute pass (a read-modify-write whose reads are texel
  // fetches, the cheap reads on lavapipe).
  ComputeSampledStorageWrite,
  // A colour image that the pass's own code renders into and blends over
  // (a module that records its own render passes into the graph's command
  // buffer): the attachment's layout and stages without the graph beginning
  // rendering. Declared with write().
  ColorAttachmentByPass,
  VertexSampled,  // an image sampled in vertex and fragment shaders (what a host may do with a map it is handed)
  // A buffer that a compute pass reads through a uniform texel view where an
  // earlier pass wrote it, and with storage loads where the pass itself did.
  ComputeSampledStorageReadWrite,
};
inline constexpr uint32_t kAccessCount = 17;

struct AccessInfo {
  const char* name;
  VkPipelineStageFlags2 stages;
  VkAccessFlags2 accesses;
  VkImageLayout layout;  // for images
  bool reads;
  bool writes;
  bool appliesToImages;
  bool appliesToBuffers;
  VkImageUsageFlags imageUsage;
  VkBufferUsageFlags bufferUsage;
};

// Throws std::logic_error for a value outside the enum.
const AccessInfo& accessInfo(Access access);

}  // namespace engine
