#include "engine/gpu/image.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <utility>

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"

namespace engine {

VkImageAspectFlags aspectOf(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
      return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    default:
      return VK_IMAGE_ASPECT_COLOR_BIT;
  }
}

VkDeviceSize levelZeroBytes(const ImageDesc& desc) {
  return VkDeviceSize{desc.extent.width} * desc.extent.height * desc.extent.depth * bytesPerTexel(desc.format);
}

uint32_t bytesPerTexel(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8_UINT:
      return 1;
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R16_UNORM:
    case VK_FORMAT_D16_UNORM:
      return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
      return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
      return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT:
      return 16;
    default:
      throw std::invalid_argument("bytesPerTexel: format " + std::to_string(format) + " is not supported");
  }
}

uint32_t fullMipCount(uint32_t width, uint32_t height) {
  return static_cast<uint32_t>(std::bit_width(std::max(width, height)));
}

Image::Image(GpuContext& context, const ImageDesc& desc, std::string name)
    : context_(&context), desc_(desc), name_(std::move(name)) {
  const VkExtent3D e = desc.extent;
  if (e.width == 0 || e.height == 0 || e.depth == 0)
    throw std::runtime_error("image '" + name_ + "' has an empty extent " + std::to_string(e.width) + "x" +
                             std::to_string(e.height) + "x" + std::to_string(e.depth));
  const VkPhysicalDeviceLimits& limits = context.limits();
  const uint32_t maxDimension = desc.type == VK_IMAGE_TYPE_3D ? limits.maxImageDimension3D : limits.maxImageDimension2D;
  if (std::max({e.width, e.height, e.depth}) > maxDimension)
    throw std::runtime_error("image '" + name_ + "' exceeds the device's largest dimension " +
                             std::to_string(maxDimension));

  VkImageFormatProperties supported;
  if (context.vk().GetPhysicalDeviceImageFormatProperties(context.physicalDevice(), desc.format, desc.type,
                                               VK_IMAGE_TILING_OPTIMAL, desc.usage, 0, &supported) != VK_SUCCESS)
    throw std::runtime_error("image '" + name_ + "': the device does not support format " +
                             std::to_string(desc.format) + " with usage flags " + std::to_string(desc.usage) +
                             " for this image type");

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = desc.type;
  info.format = desc.format;
  info.extent = e;
  info.mipLevels = desc.mipLevels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  if (const VkResult result = context.vk().CreateImage(context.device(), &info, context.allocator(), &image_); result != VK_SUCCESS)
    throw std::runtime_error("cannot create image '" + name_ + "': vkCreateImage returned " + vkResultName(result));
  try {
    VkMemoryRequirements requirements;
    context.vk().GetImageMemoryRequirements(context.device(), image_, &requirements);
    allocation_ = context.memory().allocate(requirements, MemoryUsage::DeviceLocal, name_);
    VK_CHECK(context.vk().BindImageMemory(context.device(), image_, allocation_.memory, 0));

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image_;
    viewInfo.viewType = desc.type == VK_IMAGE_TYPE_3D ? VK_IMAGE_VIEW_TYPE_3D : VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = desc.format;
    viewInfo.subresourceRange = {aspectOf(desc.format), 0, desc.mipLevels, 0, 1};
    VK_CHECK(context.vk().CreateImageView(context.device(), &viewInfo, context.allocator(), &view_));
  } catch (...) {
    destroy();
    throw;
  }
  context.setDebugName(image_, VK_OBJECT_TYPE_IMAGE, name_);
  context.setDebugName(view_, VK_OBJECT_TYPE_IMAGE_VIEW, name_);
}

Image::~Image() { destroy(); }

Image::Image(Image&& other) noexcept
    : context_(other.context_),
      desc_(other.desc_),
      name_(std::move(other.name_)),
      image_(std::exchange(other.image_, VK_NULL_HANDLE)),
      view_(std::exchange(other.view_, VK_NULL_HANDLE)),
      allocation_(std::exchange(other.allocation_, Allocation{})) {}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    destroy();
    context_ = other.context_;
    desc_ = other.desc_;
    name_ = std::move(other.name_);
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    allocation_ = std::exchange(other.allocation_, Allocation{});
  }
  return *this;
}

void Image::destroy() noexcept {
  if (!context_) return;
  if (view_ != VK_NULL_HANDLE) context_->vk().DestroyImageView(context_->device(), view_, context_->allocator());
  if (image_ != VK_NULL_HANDLE) context_->vk().DestroyImage(context_->device(), image_, context_->allocator());
  context_->memory().release(allocation_);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
}

}  // namespace engine
