#include "modules/clouds/render/static_density.h"

#include "engine/core/input_error.h"
#include "engine/gpu/buffer_view.h"
#include "engine/gpu/context.h"
#include "engine/gpu/memory.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/sim/density_support.h"

namespace clouds {
namespace {

// The pairs' image, once the device is known to hold it: float pairs, and as much again to upload them, refused by
// name before an allocation fails.
engine::ImageDesc pairImageDesc(engine::GpuContext& context, const GridSize& size) {
  const std::size_t bytes = std::size_t{2} * size.voxels() * pairBytes(DensityPrecision::Float);
  const std::size_t left = context.memory().deviceLocalBytesLeft();
  if (bytes > left) {
    const engine::SizesApart sizes = engine::mebibytesApart(bytes, left);
    throw engine::InputError("a static " + size.text() + " density needs " + sizes.first +
                             " of device memory (its float pairs and their upload); the device has " + sizes.second + " left");
  }
  return engine::ImageDesc::image3D({size.x, size.y, size.z}, pairFormat(DensityPrecision::Float),
                                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
}

}  // namespace

StaticDensity::StaticDensity(engine::GpuContext& context, const GridSize& size, const std::vector<float>& density,
                             std::string name)
    : size_(size),
      name_(std::move(name)),
      image_(context, pairImageDesc(context, size), name_ + " density pairs") {
  std::vector<float> pairs;
  pairs.reserve(density.size() * 2);
  for (float d : density) pairs.insert(pairs.end(), {d, d});
  engine::uploadToImage(context, image_, std::as_bytes(std::span(pairs)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  tracking_.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;  // the upload made it visible to every later command
  supportGrid_ = SupportGrid::of(size);
  const std::vector<uint32_t> support = supportCpu(density, size, supportGrid_);
  support_ = engine::createStorageBuffer(context, support, name_ + " support");
  supportTexels_ = engine::createBufferView(context, support_, VK_FORMAT_R32_UINT, name_ + " support texels");
  content_ = densityContent(size, density);
}

DensityFrame StaticDensity::addPasses(engine::RenderGraph& graph) {
  return {graph.importImage(name_ + " density pairs", engine::importOf(image_, tracking_)), 1.0f,
          {graph.importBuffer(name_ + " support", engine::importOf(support_, supportTracking_)), supportTexels_.get()},
          supportGrid_, content_};
}

}  // namespace clouds
