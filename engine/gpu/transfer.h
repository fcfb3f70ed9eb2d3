#pragma once
// Moving bytes between the host and GPU resources outside the frame loop
// (asset upload, test readback). Each call submits and waits.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "engine/gpu/buffer.h"

namespace engine {

class GpuContext;
class Image;

void uploadToBuffer(GpuContext& context, const Buffer& dst, std::span<const std::byte> data, VkDeviceSize offset = 0);
std::vector<std::byte> readBuffer(GpuContext& context, const Buffer& src);

// A device-local storage buffer (also a transfer source and destination,
// and readable through uniform texel-buffer views) holding `bytes`; at least
// 16 bytes long, as Vulkan has no empty buffers.
Buffer createStorageBuffer(GpuContext& context, std::span<const std::byte> bytes, const std::string& name);
template <typename T>
Buffer createStorageBuffer(GpuContext& context, const std::vector<T>& values, const std::string& name) {
  return createStorageBuffer(context, std::as_bytes(std::span(values)), name);
}

// The buffer's contents as whole values of T.
template <typename T>
std::vector<T> readBufferAs(GpuContext& context, const Buffer& src) {
  const std::vector<std::byte> bytes = readBuffer(context, src);
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

// Uploads level 0 (tightly packed texels), optionally generates the other
// mip levels by blitting, and leaves every level in `finalLayout`.
void uploadToImage(GpuContext& context, const Image& dst, std::span<const std::byte> texels, VkImageLayout finalLayout,
                   bool generateMips = false);
// Reads level 0 back as tightly packed texels; `currentLayout` is kept.
std::vector<std::byte> readImage(GpuContext& context, const Image& src, VkImageLayout currentLayout);
// The same as whole values of T (a channel's type).
template <typename T>
std::vector<T> readImageAs(GpuContext& context, const Image& src, VkImageLayout currentLayout) {
  const std::vector<std::byte> bytes = readImage(context, src, currentLayout);
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

}  // namespace engine
