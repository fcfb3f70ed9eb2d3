#include "engine/gpu/buffer_view.h"

#include <stdexcept>
#include <string>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "engine/gpu/vk_check.h"

namespace engine {

DeviceHandle<VkBufferView> createBufferView(GpuContext& context, const Buffer& buffer, VkFormat format,
                                            std::string_view name, VkDeviceSize offset, VkDeviceSize range) {
  const std::string where = "buffer view '" + std::string(name) + "' of buffer '" + buffer.name() + "'";
  constexpr VkBufferUsageFlags kTexelUsage =
      VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT;
  if ((buffer.desc().usage & kTexelUsage) == 0)
    throw std::runtime_error(where + ": the buffer was not created with texel-buffer usage");
  const VkFormatProperties& properties = context.formatProperties(format);
  VkFormatFeatureFlags needed = 0;
  if (buffer.desc().usage & VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT) needed |= VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT;
  if (buffer.desc().usage & VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT) needed |= VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT;
  if ((properties.bufferFeatures & needed) != needed)
    throw std::runtime_error(where + ": the device cannot use format " + std::to_string(format) +
                             " in a texel buffer");
  uint32_t texelBytes = 0;
  try {
    texelBytes = bytesPerTexel(format);
  } catch (const std::invalid_argument&) {
    throw std::runtime_error(where + ": format " + std::to_string(format) + " has no known texel size");
  }
  const VkDeviceSize alignment = context.limits().minTexelBufferOffsetAlignment;
  if (offset % alignment != 0)
    throw std::runtime_error(where + ": offset " + std::to_string(offset) + " is not a multiple of " +
                             std::to_string(alignment));
  if (offset >= buffer.size()) throw std::runtime_error(where + ": offset " + std::to_string(offset) + " is past the end");
  const VkDeviceSize rest = buffer.size() - offset;
  if (range != VK_WHOLE_SIZE && (range == 0 || range > rest || range % texelBytes != 0))
    throw std::runtime_error(where + ": range " + std::to_string(range) + " from offset " + std::to_string(offset) +
                             " is not a whole, non-zero number of " + std::to_string(texelBytes) +
                             "-byte texels inside the buffer's " + std::to_string(buffer.size()) + " bytes");
  // The view's texels (the driver would round a whole-size view down the same
  // way); explicit, so the limit below checks what is created.
  const VkDeviceSize texels = (range == VK_WHOLE_SIZE ? rest : range) / texelBytes;
  if (texels == 0) throw std::runtime_error(where + ": less than one texel from offset " + std::to_string(offset));
  if (texels > context.limits().maxTexelBufferElements)
    throw std::runtime_error(where + ": " + std::to_string(texels) + " texels exceed the device's maxTexelBufferElements (" +
                             std::to_string(context.limits().maxTexelBufferElements) + ")");
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer.get();
  info.format = format;
  info.offset = offset;
  info.range = texels * texelBytes;
  VkBufferView view;
  VK_CHECK(context.vk().CreateBufferView(context.device(), &info, context.allocator(), &view));
  context.setDebugName(view, VK_OBJECT_TYPE_BUFFER_VIEW, name);
  return {context.device(), view, context.vk().DestroyBufferView, context.allocator()};
}

}  // namespace engine
