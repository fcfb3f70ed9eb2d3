#pragma once
#include <vulkan/vulkan.h>

#include <string>

#include "engine/gpu/memory.h"

namespace engine {

class GpuContext;

struct ImageDesc {
  VkImageType type = VK_IMAGE_TYPE_2D;
  VkExtent3D extent{1, 1, 1};
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
  uint32_t mipLevels = 1;

  static ImageDesc image2D(uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage = 0) {
    return {VK_IMAGE_TYPE_2D, {width, height, 1}, format, usage, 1};
  }
  static ImageDesc image3D(VkExtent3D extent, VkFormat format, VkImageUsageFlags usage = 0) {
    return {VK_IMAGE_TYPE_3D, extent, format, usage, 1};
  }
  bool operator==(const ImageDesc& o) const {
    return type == o.type && extent.width == o.extent.width && extent.height == o.extent.height &&
           extent.depth == o.extent.depth && format == o.format && usage == o.usage && mipLevels == o.mipLevels;
  }
};

VkImageAspectFlags aspectOf(VkFormat format);
// Bytes per texel for the uncompressed formats vkclouds uses; throws otherwise.
uint32_t bytesPerTexel(VkFormat format);
// Bytes of mip level 0, texels tightly packed.
VkDeviceSize levelZeroBytes(const ImageDesc& desc);
// Mip levels down to 1x1 for a 2D extent.
uint32_t fullMipCount(uint32_t width, uint32_t height);

// An image with its memory and a view of every level.
class Image {
 public:
  Image() = default;
  Image(GpuContext& context, const ImageDesc& desc, std::string name);
  ~Image();
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage get() const { return image_; }
  VkImageView view() const { return view_; }
  const ImageDesc& desc() const { return desc_; }
  VkExtent3D extent() const { return desc_.extent; }
  VkFormat format() const { return desc_.format; }
  const std::string& name() const { return name_; }

 private:
  void destroy() noexcept;

  GpuContext* context_ = nullptr;
  ImageDesc desc_;
  std::string name_;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  Allocation allocation_;
};

}  // namespace engine
