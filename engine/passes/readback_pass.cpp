#include "engine/passes/readback_pass.h"

#include <stdexcept>

namespace engine {

void addReadbackPass(RenderGraph& graph, const std::string& name, ImageHandle image, Buffer& buffer, ResourceState& state) {
  const ImageDesc desc = graph.imageDesc(image);
  if (buffer.size() < levelZeroBytes(desc))
    throw std::logic_error("readback pass '" + name + "': buffer '" + buffer.name() + "' holds " +
                           std::to_string(buffer.size()) + " bytes, the image needs " + std::to_string(levelZeroBytes(desc)));
  ImportedBuffer imported = importOf(buffer, state);
  imported.hasFinalAccess = true;
  imported.finalAccess = Access::HostRead;
  const BufferHandle target = graph.importBuffer(name, imported);
  struct Data {
    ImageHandle image;
    BufferHandle buffer;
  };
  graph.addPass<Data>(
      name,
      [&](PassBuilder& b, Data& d) {
        d.image = b.read(image, Access::TransferSrc);
        d.buffer = b.write(target, Access::TransferDst);
      },
      [extent = desc.extent](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = extent;
        vkCmdCopyImageToBuffer(cmd, r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(d.buffer), 1, &region);
      });
}

}  // namespace engine
