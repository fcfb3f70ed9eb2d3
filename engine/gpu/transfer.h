#pragma once
// Moving bytes between the host and GPU resources outside the frame loop
// (asset upload, test readback). Each call submits and waits.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <vector>

namespace engine {

class Buffer;
class GpuContext;
class Image;

void uploadToBuffer(GpuContext& context, const Buffer& dst, std::span<const std::byte> data, VkDeviceSize offset = 0);
std::vector<std::byte> readBuffer(GpuContext& context, const Buffer& src);

// Uploads level 0 (tightly packed texels), optionally generates the other
// mip levels by blitting, and leaves every level in `finalLayout`.
void uploadToImage(GpuContext& context, const Image& dst, std::span<const std::byte> texels, VkImageLayout finalLayout,
                   bool generateMips = false);
// Reads level 0 back as tightly packed texels; `currentLayout` is kept.
std::vector<std::byte> readImage(GpuContext& context, const Image& src, VkImageLayout currentLayout);

template <typename T>
std::span<const std::byte> asBytes(std::span<const T> values) {
  return std::as_bytes(values);
}

}  // namespace engine
