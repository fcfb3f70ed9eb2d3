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
  VkFormatProperties properties;
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
  VkFormatFeatureFlags needed = 0;
  if (buffer.desc().usage & VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT) needed |= VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT;
  if (buffer.desc().usage & VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT) needed |= VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT;
  if ((properties.bufferFeatures & needed) != needed)
    throw std::runtime_error(where + ": the device cannot use format " + std::to_string(format) +
                             " in a texel buffer");
  const VkDeviceSize alignment = context.limits().minTexelBufferOffsetAlignment;
  if (offset % alignment != 0)
    throw std::runtime_error(where + ": offset " + std::to_string(offset) + " is not a multiple of " +
                             std::to_string(alignment));
  if (offset >= buffer.size()) throw std::runtime_error(where + ": offset " + std::to_string(offset) + " is past the end");
  const VkDeviceSize bytes = range == VK_WHOLE_SIZE ? buffer.size() - offset : range;
  const VkDeviceSize texels = bytes / bytesPerTexel(format);
  if (texels > context.limits().maxTexelBufferElements)
    throw std::runtime_error(where + ": " + std::to_string(texels) + " texels exceed the device's maxTexelBufferElements (" +
                             std::to_string(context.limits().maxTexelBufferElements) + ")");
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer.get();
  info.format = format;
  info.offset = offset;
  // A whole number of texels: VK_WHOLE_SIZE would leave a partial last texel.
  info.range = texels * bytesPerTexel(format);
  VkBufferView view;
  VK_CHECK(vkCreateBufferView(context.device(), &info, nullptr, &view));
  context.setDebugName(view, VK_OBJECT_TYPE_BUFFER_VIEW, name);
  return {context.device(), view, vkDestroyBufferView};
}

}  // namespace engine
