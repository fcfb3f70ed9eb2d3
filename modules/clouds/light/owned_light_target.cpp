#include "modules/clouds/light/owned_light_target.h"

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer_view.h"
#include "engine/gpu/context.h"
#include "engine/gpu/transfer.h"

namespace clouds {

OwnedLightTarget::OwnedLightTarget(engine::GpuContext& context, const GridSize& size, const std::string& name)
    : context_(context),
      image_(context,
             engine::ImageDesc::image3D({size.x, size.y, size.z}, kLightFormat,
                                        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
             name + " image"),
      buffer_(context,
              {size.voxels() * 4 * sizeof(float),
               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
              name + " buffer"),
      texels_(engine::createBufferView(context, buffer_, kLightFormat, name + " texels")),
      carry_(context, {LightSweepKernel::rayCarryBytes(size), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT}, name + " carry"),
      sky_(context,
           engine::ImageDesc::image3D({size.x, size.y, size.z}, kSkyOrdersFormat,
                                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
           name + " sky orders") {
  context.submitAndWait([&](VkCommandBuffer cmd) {
    for (const engine::Image* image : {&image_, &sky_})
      engine::imageBarrier(context.vk(), cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  });
}

std::vector<float> OwnedLightTarget::readSky() { return engine::readImageAs<float>(context_, sky_, VK_IMAGE_LAYOUT_GENERAL); }

std::vector<float> OwnedLightTarget::read(LightSweepMethod method) {
  if (method == LightSweepMethod::PerSlice) return engine::readBufferAs<float>(context_, buffer_);
  return engine::readImageAs<float>(context_, image_, VK_IMAGE_LAYOUT_GENERAL);
}

}  // namespace clouds
