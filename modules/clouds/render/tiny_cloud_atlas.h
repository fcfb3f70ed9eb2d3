#pragma once
// The atlas of tiny clouds: for each cloud a few pixels across on screen
// (CloudQuality::tinyCloudPixels), a slot of kTinySlotCells a side holding a
// coarse copy of its density pairs, light and sky orders in the box's axes
// (tiny_cloud_bake.comp.glsl), so that one draw marches all of them
// (tiny_cloud_march.*.glsl). On lavapipe a cloud's own draw costs 10-20 us
// however few pixels it covers; the copy is made again only when the density
// steps or the light changes, at most kBakesPerFrame a frame (the others are
// drawn the usual way meanwhile). A slot is the cloud's until it is removed.
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/sampler.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/render/cloud_instance.h"

namespace clouds {

// The atlas's images as one frame's graph knows them.
struct TinyAtlasFrame {
  engine::ImageHandle density, light;
};

// What a copy is of: which density, light volume and orientation, and how far they had come. A step of the
// density or a light update makes the copy one behind (TinyCloudAtlas::behind); anything else, another cloud.
struct TinyCopyOf {
  const void* density = nullptr;
  const void* light = nullptr;
  uint32_t orientation = 0;
  uint64_t steps = 0, lightUpdates = 0;
  bool operator==(const TinyCopyOf&) const = default;
};

class TinyCloudAtlas {
 public:
  // Slots are kSlotsAcross x kSlotsAcross a layer; the atlas grows by whole layers, up to kMaxLayers.
  static constexpr uint32_t kSlotsAcross = 8, kMaxLayers = 32, kMaxSlots = kSlotsAcross * kSlotsAcross * kMaxLayers;
  static constexpr uint32_t kBakesPerFrame = 32;

  explicit TinyCloudAtlas(engine::GpuContext& context);

  // Room for `clouds` slots, as far as kMaxLayers allow. Growing makes new images with no slot baked: the old
  // ones are returned (else null), for the frames in flight that may still read them.
  std::shared_ptr<void> reserve(std::size_t clouds);
  // Cloud `id`'s slot (CloudFrame::tinySlot) if it holds a copy of `cloud` as it is now (`now`).
  std::optional<glm::uvec4> current(uint64_t id, const TinyCopyOf& now, const CloudFrame& cloud) const;
  // Its slot if the copy there is of the same density, light and orientation at most a step and a light update
  // behind `now` (drawn with the state it holds, as a deferred step shows: CloudFrame::blend 1).
  std::optional<glm::uvec4> behind(uint64_t id, const TinyCopyOf& now, const CloudFrame& cloud) const;
  // A new frame: kBakesPerFrame copies left for it (shared by its calls, recordShadows and record).
  void newFrame() { bakedThisFrame_ = 0; }
  // Whether another cloud can be baked this frame (a slot free or its own, and bakes left).
  bool mayBake(uint64_t id) const;
  // Queues a copy of `cloud` as it is now (`now`) into cloud `id`'s slot (given one now); returns the slot.
  glm::uvec4 queueBake(uint64_t id, const TinyCopyOf& now, const CloudFrame& cloud);
  // The frame's copies, one pass, and the atlas as the march reads it. Call once a graph, after queueBake.
  TinyAtlasFrame addPasses(engine::RenderGraph& graph);
  // A removed cloud's slot is free again.
  void release(uint64_t id);
  std::size_t held() const { return slotOf_.size(); }  // slots given to clouds
  bool holds(uint64_t id) const { return slotOf_.contains(id); }
  VkSampler sampler() const { return sampler_.get(); }

 private:
  struct Images {
    engine::Image density, light;
    engine::ResourceState densityState, lightState;
  };
  struct Bake {
    CloudFrame cloud;
    glm::uvec4 slot;
  };
  // The slot's first texel, and its light's texels for `cloud` (shared::slotLightCells).
  glm::uvec4 slotOf(uint32_t slot, const CloudFrame& cloud) const;
  uint32_t slots() const { return layers_ * kSlotsAcross * kSlotsAcross; }

  engine::GpuContext& context_;
  engine::Pipeline bakePipeline_;
  engine::DeviceHandle<VkSampler> sampler_, densitySampler_;
  std::shared_ptr<Images> images_;
  uint32_t layers_ = 0;
  std::map<uint64_t, uint32_t> slotOf_;          // by cloud id
  std::vector<std::optional<TinyCopyOf>> copyOf_;  // by slot: what it holds
  std::vector<uint32_t> free_;
  std::vector<Bake> bakes_;  // queued for the graph being recorded
  uint32_t bakedThisFrame_ = 0;
};

}  // namespace clouds
