#include "engine/platform/headless_target.h"

#include <cstring>

#include "engine/passes/readback_pass.h"

namespace engine {

HeadlessTarget::HeadlessTarget(GpuContext& context, VkExtent2D extent)
    : extent_(extent),
      image_(context, ImageDesc::image2D(extent.width, extent.height, kFormat,
                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
             "headless output"),
      readback_(context, {levelZeroBytes(image_.desc()), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::HostReadback},
                "headless readback") {}

ImageHandle HeadlessTarget::importOutput(RenderGraph& graph) { return graph.importImage("output", importOf(image_, imageState_)); }

void HeadlessTarget::addOutputPass(RenderGraph& graph, ImageHandle output) {
  addReadbackPass(graph, "readback", output, readback_, readbackState_);
}

Rgba8Image HeadlessTarget::pixels() const {
  Rgba8Image image{extent_.width, extent_.height, std::vector<uint8_t>(readback_.size())};
  std::memcpy(image.pixels.data(), readback_.mapped(), readback_.size());
  return image;
}

}  // namespace engine
