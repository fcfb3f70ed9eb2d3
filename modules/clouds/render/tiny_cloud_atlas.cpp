#include "modules/clouds/render/tiny_cloud_atlas.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "modules/clouds/cloud_shaders.h"
#include "shared/cloud_render_interface.h"

namespace clouds {

TinyCloudAtlas::TinyCloudAtlas(engine::GpuContext& context)
    : context_(context),
      bakePipeline_(engine::createComputePipeline(context, {"tiny cloud bake", cloudShader("tiny_cloud_bake.comp"),
                                                            {shared::kTinySlotCells, shared::kTinySlotCells, 1},
                                                            sizeof(shared::TinyBakePush)})),
      sampler_(engine::createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                               VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f},
                                     "tiny cloud atlas")),
      densitySampler_(engine::createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, 0.0f,
                                                      VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK},
                                            "tiny cloud bake density")) {}

std::shared_ptr<void> TinyCloudAtlas::reserve(std::size_t clouds) {
  const std::size_t perLayer = kSlotsAcross * kSlotsAcross;
  const auto needed = static_cast<uint32_t>(std::min<std::size_t>((clouds + perLayer - 1) / perLayer, kMaxLayers));
  if (needed <= layers_) return nullptr;
  uint32_t layers = std::max(layers_, 1u);
  while (layers < needed) layers *= 2;
  layers = std::min(layers, kMaxLayers);
  const uint32_t across = kSlotsAcross * shared::kTinySlotCells;
  const VkExtent3D extent{across, across, layers * shared::kTinySlotCells};
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
  auto images = std::make_shared<Images>(Images{
      engine::Image(context_, engine::ImageDesc::image3D(extent, VK_FORMAT_R16G16B16A16_SFLOAT, usage), "tiny cloud atlas density"),
      engine::Image(context_, engine::ImageDesc::image3D(extent, VK_FORMAT_R16G16B16A16_SFLOAT, usage), "tiny cloud atlas light"),
      {}, {}});
  std::swap(images, images_);
  layers_ = layers;
  // Nothing is baked in the new images: every cloud keeps its slot and is copied again.
  copyOf_.assign(slots(), std::nullopt);
  free_.clear();
  std::vector<bool> taken(slots(), false);
  for (const auto& [id, slot] : slotOf_) taken[slot] = true;
  for (uint32_t slot = slots(); slot-- > 0;)
    if (!taken[slot]) free_.push_back(slot);
  bakes_.clear();
  return images;
}

glm::uvec4 TinyCloudAtlas::slotOf(uint32_t slot, const CloudFrame& cloud) const {
  const uint32_t perLayer = kSlotsAcross * kSlotsAcross;
  const glm::uvec3 origin = glm::uvec3(slot % kSlotsAcross, slot % perLayer / kSlotsAcross, slot / perLayer) * shared::kTinySlotCells;
  const glm::uvec3 light = glm::min(glm::uvec3(cloud.lightCells.x, cloud.lightCells.y, cloud.lightCells.z),
                                    glm::uvec3(shared::kTinySlotCells));
  return glm::uvec4(origin, light.x | light.y << 4 | light.z << 8);
}

std::optional<glm::uvec4> TinyCloudAtlas::current(uint64_t id, const TinyCopyOf& now, const CloudFrame& cloud) const {
  const auto found = slotOf_.find(id);
  if (found == slotOf_.end() || copyOf_[found->second] != now) return std::nullopt;
  return slotOf(found->second, cloud);
}

std::optional<glm::uvec4> TinyCloudAtlas::behind(uint64_t id, const TinyCopyOf& now, const CloudFrame& cloud) const {
  const auto found = slotOf_.find(id);
  if (found == slotOf_.end() || !copyOf_[found->second]) return std::nullopt;
  const TinyCopyOf& held = *copyOf_[found->second];
  const bool same = held.density == now.density && held.light == now.light && held.orientation == now.orientation;
  if (!same || now.steps - held.steps > 1 || now.lightUpdates - held.lightUpdates > 1) return std::nullopt;
  return slotOf(found->second, cloud);
}

bool TinyCloudAtlas::mayBake(uint64_t id) const {
  return bakedThisFrame_ < kBakesPerFrame && (slotOf_.contains(id) || !free_.empty());
}

glm::uvec4 TinyCloudAtlas::queueBake(uint64_t id, const TinyCopyOf& now, const CloudFrame& cloud) {
  if (!mayBake(id)) throw std::logic_error("tiny cloud atlas: no slot or bake left for cloud " + std::to_string(id));
  auto found = slotOf_.find(id);
  if (found == slotOf_.end()) {
    found = slotOf_.emplace(id, free_.back()).first;
    free_.pop_back();
  }
  copyOf_[found->second] = now;
  const glm::uvec4 slot = slotOf(found->second, cloud);
  bakes_.push_back({cloud, slot});
  ++bakedThisFrame_;
  return slot;
}

void TinyCloudAtlas::release(uint64_t id) {
  const auto found = slotOf_.find(id);
  if (found == slotOf_.end()) return;
  copyOf_[found->second] = std::nullopt;
  free_.push_back(found->second);
  slotOf_.erase(found);
}

TinyAtlasFrame TinyCloudAtlas::addPasses(engine::RenderGraph& graph) {
  if (!images_) return {};
  TinyAtlasFrame atlas{graph.importImage("tiny cloud atlas density", engine::importOf(images_->density, images_->densityState)),
                       graph.importImage("tiny cloud atlas light", engine::importOf(images_->light, images_->lightState))};
  if (bakes_.empty()) return atlas;
  struct Data {
    engine::ImageHandle density, light;
  };
  std::vector<Bake> bakes;
  std::swap(bakes, bakes_);
  const Data& pass = graph.addPass<Data>(
      "tiny cloud bake",
      [&](engine::PassBuilder& b, Data& d) {
        std::set<std::pair<uint32_t, uint32_t>> declared;  // instances share a density; a light may be its sky orders
        for (const Bake& bake : bakes)
          for (const engine::ImageHandle image : {bake.cloud.pairs, bake.cloud.light, bake.cloud.skyOrders})
            if (declared.insert({image.index, image.version}).second) b.read(image, engine::Access::ComputeSampled);
        d.density = b.write(atlas.density, engine::Access::ComputeStorageWrite);
        d.light = b.write(atlas.light, engine::Access::ComputeStorageWrite);
      },
      [this, bakes](const engine::PassResources& r, const Data& d, VkCommandBuffer cmd) {
        bakePipeline_.bind(cmd);
        for (std::size_t i = 0; i < bakes.size(); ++i) {
          const Bake& bake = bakes[i];
          engine::DescriptorWriter(bakePipeline_)
              .image(0, r.view(bake.cloud.pairs), densitySampler_.get())
              .image(1, r.view(bake.cloud.light), sampler_.get())
              .image(2, r.view(bake.cloud.skyOrders), sampler_.get())
              .image(3, r.view(d.density))
              .image(4, r.view(d.light))
              .push(cmd);
          const GridSize& grid = bake.cloud.grid;
          const bool finer = std::max({grid.x, grid.y, grid.z}) > shared::kTinySlotCells;
          bakePipeline_.push(cmd, shared::TinyBakePush{glm::uvec4(glm::uvec3(bake.slot), bake.cloud.orientation),
                                                       glm::uvec4(finer ? 2u : 1u, bake.slot.w, 0u, 0u)});
          bakePipeline_.dispatch(cmd, shared::kTinySlotCells, shared::kTinySlotCells, shared::kTinySlotCells);
          // Slots are apart, but the images are one resource to the validation's hazard tracking.
          if (i + 1 < bakes.size()) engine::computeToComputeBarrier(context_.vk(), cmd);
        }
      });
  return {pass.density, pass.light};
}

}  // namespace clouds
