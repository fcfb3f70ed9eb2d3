#include <cstring>

#include <glm/gtc/packing.hpp>

#include "engine/gpu/context.h"
#include "engine/gpu/transfer.h"
#include "engine/graph/run_now.h"
#include "modules/clouds/sim/bit_packing.h"
#include "modules/clouds/sim/cloud_simulation.h"

// CloudSimulation's reading back, between frames (tools, tests, the public readDensity).
namespace clouds {

CaState CloudSimulation::readState() {
  return unpackState(engine::readBufferAs<uint32_t>(context_, state_.buffer(current_)), settings_.ca.size, layout_);
}

std::vector<glm::vec2> CloudSimulation::readPairs() {
  return decodePairs(engine::readBuffer(context_, pairs_), pairRowLength(settings_.ca.size));
}

std::vector<uint32_t> CloudSimulation::readPairSupport() { return engine::readBufferAs<uint32_t>(context_, pairSupport_); }

std::vector<glm::vec2> CloudSimulation::readPairImage() {
  return decodePairs(engine::readImage(context_, pairImage_, pairImageTracking_.layout), settings_.ca.size.x);
}

std::vector<glm::vec2> CloudSimulation::decodePairs(const std::vector<std::byte>& bytes, uint32_t rowLength) const {
  const GridSize& size = settings_.ca.size;
  std::vector<glm::vec2> pairs(size.voxels());
  for (std::size_t v = 0; v < pairs.size(); ++v) {
    const std::size_t at = v / size.x * rowLength + v % size.x;
    if (settings_.densityPrecision == DensityPrecision::Float) {
      std::memcpy(&pairs[v], &bytes[at * 8], 8);
    } else {
      uint32_t packed;
      std::memcpy(&packed, &bytes[at * 4], 4);
      pairs[v] = glm::unpackHalf2x16(packed);
    }
  }
  return pairs;
}

std::vector<float> CloudSimulation::readDensity(float a) {
  const std::size_t voxels = settings_.ca.size.voxels();
  const engine::Buffer density(context_, {voxels * sizeof(float), kStorageUpload}, name_ + " blended density");
  // What the frames sample: the pair image, laid out as the pairs buffer (which may already hold the next step).
  const engine::Buffer shown(context_, {pairBufferBytes(settings_.ca.size, settings_.densityPrecision), kStorageUpload},
                             name_ + " shown pairs");
  engine::ResourceState densityTracking, shownTracking;
  engine::runGraphNow(context_, [&](engine::RenderGraph& graph) {
    const engine::ImageHandle image = graph.importImage(name_ + " density pair image", engine::importOf(pairImage_, pairImageTracking_));
    struct Copy {
      engine::ImageHandle image;
      engine::BufferHandle pairs;
    };
    const engine::BufferHandle pairs = graph.addPass<Copy>(
        name_ + " shown pairs",
        [&](engine::PassBuilder& b, Copy& d) {
          d.image = b.read(image, engine::Access::TransferSrc);
          d.pairs = b.write(graph.importBuffer(name_ + " shown pairs", engine::importOf(shown, shownTracking)),
                            engine::Access::TransferDst);
        },
        [this](const engine::PassResources& r, const Copy& d, VkCommandBuffer cmd) {
          const VkBufferImageCopy region =
              pairUploadRegion(settings_.ca.size, settings_.densityPrecision, VoxelBox::of(settings_.ca.size));
          context_.vk().CmdCopyImageToBuffer(cmd, r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(d.pairs), 1, &region);
        }).pairs;
    const engine::BufferHandle target = graph.importBuffer(name_ + " blended density", engine::importOf(density, densityTracking));
    struct Data {
      engine::BufferHandle pairs, density;
    };
    graph.addPass<Data>(
        name_ + " density blend",
        [&](engine::PassBuilder& b, Data& d) {
          d.pairs = b.read(pairs, engine::Access::ComputeStorageRead);
          d.density = b.write(target, engine::Access::ComputeStorageWrite);
        },
        [&](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
          kernels_.blend.record(cmd, r.buffer(d.pairs), r.buffer(d.density), settings_.ca.size, settings_.densityPrecision, a);
        });
  });
  return engine::readBufferAs<float>(context_, density);
}

}  // namespace clouds
