#include "tools/cloud_bench/density_bench.h"

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/buffer_view.h"
#include "engine/gpu/image.h"
#include "engine/gpu/transfer.h"
#include "modules/clouds/sim/content_bounds.h"
#include "modules/clouds/sim/density.h"
#include "modules/clouds/sim/density_gpu.h"
#include "modules/clouds/sim/density_support.h"

namespace bench {

DensityBenchResult benchmarkDensity(engine::GpuContext& context, engine::FrameRecorder& recorder, const DensityBenchInputs& in,
                                    int iterations, int comparedRounds, const std::string& compareDensity) {
  DensityBenchResult result;
  const clouds::DensityKernel kernel = clouds::DensityKernel::make(kBenchDensityRadius);
  const engine::Buffer weights = engine::createStorageBuffer(context, clouds::densityWeightsData(kernel), "bench weights");
  const auto weightTexels = engine::createBufferView(context, weights, VK_FORMAT_R32_SFLOAT, "bench weight texels");
  const clouds::DensityPrecision precision = clouds::DensityPrecision::Half;
  // As CloudSimulation does: after a first, whole run, smoothing and upload
  // cover the content box (outside it the pairs stay (0, 0)).
  const clouds::VoxelBox content = clouds::simulationContent(in.config, in.field, in.initial, kBenchDensityRadius);
  // The pair support of the last two states, as the simulation's support pass
  // leaves it for the next smoothing: it covers both halves of every pair below.
  const clouds::SupportGrid grid = clouds::SupportGrid::of(in.config.size);
  const engine::Buffer stateSupport(context, {grid.count() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT}, "bench state support");
  const engine::Buffer pairSupport(
      context, {grid.count() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
      "bench pair support");
  const auto supportTexels = engine::createBufferView(context, pairSupport, VK_FORMAT_R32_UINT, "bench pair support texels");
  const clouds::DensitySupportKernel support(context);
  context.submitAndWait([&](VkCommandBuffer cmd) {
    for (uint32_t s = 0; s < 2; ++s) {
      if (s > 0) engine::computeToComputeBarrier(context.vk(), cmd);
      support.record(cmd, in.states.words(s), stateSupport.get(), pairSupport.get(), in.config.size, in.layout, grid,
                     kBenchDensityRadius, s == 0, content);
    }
  });
  // Pair buffers (written by the smoothing, read back through a texel view); run i
  // smooths state i % 2, the last two states in turn, as consecutive steps do.
  struct OwnPairs {
    engine::Buffer buffer;
    engine::DeviceHandle<VkBufferView> texels;
  };
  auto pairBuffer = [&](const std::string& name) {
    engine::Buffer buffer(context,
                          {clouds::pairBufferBytes(in.config.size, precision), clouds::kPairUsage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
                          name);
    auto texels = engine::createBufferView(context, buffer, clouds::kPairTexels, name + " texels");
    return OwnPairs{std::move(buffer), std::move(texels)};
  };
  auto smoothing = [&](const clouds::DensitySmoothKernel& k, const OwnPairs& into) -> RecordFunction {
    return [&, kernelOf = &k, target = &into](VkCommandBuffer cmd, int i) {
      const clouds::DensitySmoothKernel::Pairs pairs{target->buffer.get(), target->texels.get(), supportTexels.get()};
      kernelOf->record(cmd, in.states.words(static_cast<uint32_t>(i) % 2), weightTexels.get(), pairs, grid, in.config.size,
                       in.layout, kernel, precision, i == 0, content);
    };
  };
  const OwnPairs pairs = pairBuffer("bench pairs");
  const clouds::GridSize& size = in.config.size;
  const engine::Image pairImage(context,
                                engine::ImageDesc::image3D({size.x, size.y, size.z}, clouds::pairFormat(precision),
                                                           VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT),
                                "bench pair image");
  const clouds::DensitySmoothKernel smooth(context);
  result.smoothing = timeGpu(recorder, 2, iterations, smoothing(smooth, pairs));
  if (!compareDensity.empty()) {
    // The given smoothing and the built-in one, each into its own pairs.
    const clouds::DensitySmoothKernel variant(context, readSpirvFile(compareDensity));
    const OwnPairs own[2] = {pairBuffer("built-in pairs"), pairBuffer("compared pairs")};
    const std::vector<std::vector<double>> times =
        timeGpuRounds(recorder, kComparisonWarmup, comparedRounds, {smoothing(smooth, own[0]), smoothing(variant, own[1])});
    result.compared = compared(compareDensity, times,
                               engine::readBufferAs<uint32_t>(context, own[0].buffer) ==
                                   engine::readBufferAs<uint32_t>(context, own[1].buffer));
  }
  context.submitAndWait([&](VkCommandBuffer cmd) {
    engine::imageBarrier(context.vk(), cmd, pairImage, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  });
  result.upload = timeGpu(recorder, 2, iterations, [&](VkCommandBuffer cmd, int) {
    const VkBufferImageCopy region = clouds::pairUploadRegion(size, precision, content);
    vkCmdCopyBufferToImage(cmd, pairs.buffer.get(), pairImage.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  });
  return result;
}

}  // namespace bench
