#include "engine/gpu/transfer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"

namespace engine {
namespace {

Buffer stagingBuffer(GpuContext& context, VkDeviceSize size, MemoryUsage usage, const std::string& what) {
  const VkBufferUsageFlags flags =
      usage == MemoryUsage::HostUpload ? VK_BUFFER_USAGE_TRANSFER_SRC_BIT : VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  return Buffer(context, {size, flags, usage}, "staging for " + what);
}

constexpr VkPipelineStageFlags2 kAllCommands = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
constexpr VkAccessFlags2 kAnyAccess = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

// Makes transfer writes visible to the host once the submission's fence is waited on.
void transferToHost(const VulkanFunctions& vk, VkCommandBuffer cmd) {
  memoryBarrier(vk, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
}

void generateMipChain(const VulkanFunctions& vk, VkCommandBuffer cmd, const Image& image, VkImageLayout finalLayout) {
  const ImageDesc& desc = image.desc();
  int32_t width = static_cast<int32_t>(desc.extent.width), height = static_cast<int32_t>(desc.extent.height);
  for (uint32_t level = 1; level < desc.mipLevels; ++level) {
    imageBarrier(vk, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT, level - 1, 1);
    const int32_t nextWidth = std::max(1, width / 2), nextHeight = std::max(1, height / 2);
    VkImageBlit blit{};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
    blit.srcOffsets[1] = {width, height, 1};
    blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    blit.dstOffsets[1] = {nextWidth, nextHeight, 1};
    vk.CmdBlitImage(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.get(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
    imageBarrier(vk, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, finalLayout, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT, kAllCommands, kAnyAccess, level - 1, 1);
    width = nextWidth;
    height = nextHeight;
  }
  imageBarrier(vk, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, finalLayout, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
             VK_ACCESS_2_TRANSFER_WRITE_BIT, kAllCommands, kAnyAccess, desc.mipLevels - 1, 1);
}

}  // namespace

void uploadToBuffer(GpuContext& context, const Buffer& dst, std::span<const std::byte> data, VkDeviceSize offset) {
  if (offset + data.size() > dst.size())
    throw std::out_of_range("upload of " + std::to_string(data.size()) + " bytes at offset " + std::to_string(offset) +
                            " overflows buffer '" + dst.name() + "' of " + std::to_string(dst.size()) + " bytes");
  if (data.empty()) return;
  const Buffer staging = stagingBuffer(context, data.size(), MemoryUsage::HostUpload, dst.name());
  std::memcpy(staging.mapped(), data.data(), data.size());
  context.submitAndWait([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, offset, data.size()};
    context.vk().CmdCopyBuffer(cmd, staging.get(), dst.get(), 1, &region);
    memoryBarrier(context.vk(), cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kAllCommands, kAnyAccess);
  });
}

Buffer createStorageBuffer(GpuContext& context, std::span<const std::byte> bytes, const std::string& name) {
  constexpr VkBufferUsageFlags kUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  Buffer buffer(context, {std::max<VkDeviceSize>(bytes.size(), 16), kUsage}, name);
  uploadToBuffer(context, buffer, bytes);
  return buffer;
}

std::vector<std::byte> readBuffer(GpuContext& context, const Buffer& src) {
  const Buffer staging = stagingBuffer(context, src.size(), MemoryUsage::HostReadback, src.name());
  context.submitAndWait([&](VkCommandBuffer cmd) {
    memoryBarrier(context.vk(), cmd, kAllCommands, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
    const VkBufferCopy region{0, 0, src.size()};
    context.vk().CmdCopyBuffer(cmd, src.get(), staging.get(), 1, &region);
    transferToHost(context.vk(), cmd);
  });
  const auto bytes = staging.bytes();
  return {bytes.begin(), bytes.end()};
}

void uploadToImage(GpuContext& context, const Image& dst, std::span<const std::byte> texels, VkImageLayout finalLayout,
                   bool generateMips) {
  if (texels.size() != levelZeroBytes(dst.desc()))
    throw std::invalid_argument("upload to image '" + dst.name() + "' got " + std::to_string(texels.size()) +
                                " bytes, level 0 holds " + std::to_string(levelZeroBytes(dst.desc())));
  const Buffer staging = stagingBuffer(context, texels.size(), MemoryUsage::HostUpload, dst.name());
  std::memcpy(staging.mapped(), texels.data(), texels.size());
  context.submitAndWait([&](VkCommandBuffer cmd) {
    imageBarrier(context.vk(), cmd, dst, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kAllCommands, 0,
               VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {aspectOf(dst.format()), 0, 0, 1};
    region.imageExtent = dst.extent();
    context.vk().CmdCopyBufferToImage(cmd, staging.get(), dst.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    if (generateMips && dst.desc().mipLevels > 1)
      generateMipChain(context.vk(), cmd, dst, finalLayout);
    else
      imageBarrier(context.vk(), cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, finalLayout, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT, kAllCommands, kAnyAccess);
  });
}

std::vector<std::byte> readImage(GpuContext& context, const Image& src, VkImageLayout currentLayout) {
  const Buffer staging = stagingBuffer(context, levelZeroBytes(src.desc()), MemoryUsage::HostReadback, src.name());
  context.submitAndWait([&](VkCommandBuffer cmd) {
    imageBarrier(context.vk(), cmd, src, currentLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kAllCommands,
               VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {aspectOf(src.format()), 0, 0, 1};
    region.imageExtent = src.extent();
    context.vk().CmdCopyImageToBuffer(cmd, src.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.get(), 1, &region);
    imageBarrier(context.vk(), cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, currentLayout, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT, kAllCommands, kAnyAccess);
    transferToHost(context.vk(), cmd);
  });
  const auto bytes = staging.bytes();
  return {bytes.begin(), bytes.end()};
}

}  // namespace engine
