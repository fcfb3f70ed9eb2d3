#pragma once
// Texel-buffer views: a buffer read as an array of formatted texels
// (`usamplerBuffer` / `textureBuffer` in GLSL). On lavapipe a texel fetch is
// one vector gather, where a storage-buffer load runs a bounds-checked loop
// over the invocations of a SIMD group: read-mostly kernels read faster
// through a view (docs/render_graph.md, "Texel buffers").
#include <vulkan/vulkan.h>

#include <string_view>

#include "engine/gpu/device_handle.h"

namespace engine {

class Buffer;
class GpuContext;

// A view of `range` bytes of `buffer` from `offset` (VK_WHOLE_SIZE: the
// whole texels to the end). Throws std::runtime_error naming the view and the
// buffer when the buffer lacks texel-buffer usage, the device cannot use
// `format` in a texel buffer, the offset is misaligned or past the end, the
// range is not a whole, non-zero number of texels inside the buffer, or it
// exceeds maxTexelBufferElements.
DeviceHandle<VkBufferView> createBufferView(GpuContext& context, const Buffer& buffer, VkFormat format,
                                            std::string_view name, VkDeviceSize offset = 0,
                                            VkDeviceSize range = VK_WHOLE_SIZE);

}  // namespace engine
