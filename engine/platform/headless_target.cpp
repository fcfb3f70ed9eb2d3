#include "engine/platform/headless_target.h"

#include <cstring>

namespace engine {

HeadlessTarget::HeadlessTarget(GpuContext& context, VkExtent2D extent)
    : extent_(extent),
      image_(context, ImageDesc::image2D(extent.width, extent.height, kFormat,
                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
             "headless output"),
      readback_(context, {VkDeviceSize{extent.width} * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::HostReadback},
                "headless readback") {}

ImageHandle HeadlessTarget::importOutput(RenderGraph& graph) { return graph.importImage("output", importOf(image_, imageState_)); }

void HeadlessTarget::addOutputPass(RenderGraph& graph, ImageHandle output) {
  ImportedBuffer readback = importOf(readback_, readbackState_);
  readback.hasFinalAccess = true;
  readback.finalAccess = Access::HostRead;
  const BufferHandle buffer = graph.importBuffer("readback", readback);
  struct Data {
    ImageHandle image;
    BufferHandle buffer;
  };
  graph.addPass<Data>(
      "readback",
      [&](PassBuilder& b, Data& d) {
        d.image = b.read(output, Access::TransferSrc);
        d.buffer = b.write(buffer, Access::TransferDst);
      },
      [extent = extent_](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(d.buffer), 1, &region);
      });
}

Rgba8Image HeadlessTarget::pixels() const {
  Rgba8Image image{extent_.width, extent_.height, std::vector<uint8_t>(readback_.size())};
  std::memcpy(image.pixels.data(), readback_.mapped(), readback_.size());
  return image;
}

}  // namespace engine
