#pragma once
// vkclouds::Context's state: the borrowed device, the clouds by id, one set
// of per-frame resources per frame in flight, and what waits for those
// frames to finish before it is destroyed.
#include <cstdint>
#include <map>
#include <optional>
#include <memory>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/gpu_timer.h"
#include "engine/graph/transient_pool.h"
#include "modules/clouds/render/cloud_instance.h"
#include "modules/clouds/render/cloud_render_scale.h"
#include "modules/clouds/render/cloud_shadow_map.h"
#include "modules/clouds/render/clouds_renderer.h"
#include "modules/clouds/render/tiny_cloud_atlas.h"
#include "vkclouds/context.h"

namespace clouds::api {

// Objects that frames in flight may still use, destroyed once `framesInFlight` later frames were recorded.
class DeferredRelease {
 public:
  void add(uint64_t recordedFrames, std::shared_ptr<void> object) { pending_.push_back({recordedFrames, std::move(object)}); }
  // Releases what was retired `framesInFlight` or more record() calls before `recordedFrames`.
  void collect(uint64_t recordedFrames, uint32_t framesInFlight);
  std::size_t size() const { return pending_.size(); }

 private:
  struct Entry {
    uint64_t retiredAt;
    std::shared_ptr<void> object;
  };
  std::vector<Entry> pending_;
};

// What one frame in flight writes: its transients, its view uniforms and its timestamps.
struct FrameSlot {
  explicit FrameSlot(engine::GpuContext& gpu);
  engine::TransientPool transients;
  engine::Buffer viewUniforms;
  clouds::ClusterBlocks clusters;
  clouds::TinyCloudDraws tinyDraws;
  clouds::TinyShadowDraws tinyShadows;
  engine::GpuTimer timer;
  bool timed = false;  // the timer holds a recorded frame's scopes
  std::unique_ptr<engine::Image> shadow;  // made at the first recordShadows, again when the size changes
  engine::ResourceState shadowState;
};

struct CloudEntry {
  std::shared_ptr<CloudInstance> instance;
  double addedAt = 0.0;  // the context's clock when it was added: the cloud's clock starts there
  double densityAddedAt = 0.0;  // where its density's clock starts: its own addedAt, or its source's (an instance)
  // Frames in a row its due steps, or its due light, got none of the budget.
  uint32_t stepsWaited = 0, lightWaited = 0;
  bool culled = false;        // in the last frame
};

// This frame's clouds: what the march samples of those in view (in id order),
// and the light image of every cloud lit so far that a pass of this frame's
// graph uses, by id (a graph imports each image once).
// A cloud of FrameClouds::visible: its id and its instance.
struct VisibleCloud {
  uint64_t id;
  CloudInstance* instance;
};

struct FrameClouds {
  std::vector<CloudFrame> visible;
  std::map<uint64_t, engine::ImageHandle> lights;
  TinyAtlasFrame tinyAtlas;  // what the march reads tiny clouds from (CloudFrame::tinySlot)
};

// Per-kind sums of a frame's pass times: "cloud 12 light sweep" counts as "light sweep".
std::vector<vkclouds::PassTime> passTimesByKind(const std::vector<engine::ScopeTime>& scopes);

}  // namespace clouds::api

struct vkclouds::Context::Impl {
  Impl(const ContextDesc& desc, const clouds::CloudQuality& quality);

  clouds::api::CloudEntry& cloud(CloudId id, const char* what);
  std::shared_ptr<clouds::CloudInstance> makeCloud(const CloudDesc& desc, uint64_t id);
  void record(VkCommandBuffer cmd, const View& view, const Targets& targets);
  void recordShadows(VkCommandBuffer cmd, const View& view, ShadowMap& map);
  // The slot of the frame being recorded, made ready once a frame (by recordShadows or record, whichever is first):
  // the timestamps of its last frame collected, its descriptor sets freed, its timer reset.
  clouds::api::FrameSlot& beginFrame(VkCommandBuffer cmd);
  // Ends the frame being recorded: the next call begins another.
  void endFrame();
  // The frame an object retired now may still be used by: the one being recorded once recordShadows opened it.
  uint64_t retireStamp() const { return begunFrame == recordedFrames ? recordedFrames + 1 : recordedFrames; }
  // What the march samples of every cloud the view needs; the first call of a frame also adds the frame's CA
  // steps and light updates within the update budget (frame_work.cpp).
  clouds::api::FrameClouds addCloudPasses(engine::RenderGraph& graph, const clouds::CloudView& view);
  // The cloud's level of detail for its size on the last target recorded into (viewportHeight).
  // With `mayChangeLight` (the frame's first call) it may make the light coarser or finer; the light it
  // replaces waits for the frames in flight.
  void setLevelOfDetail(clouds::CloudInstance& cloud, const clouds::CloudView& view, double cloudSeconds, bool mayChangeLight);
  // Marks the clouds of `frame` a few pixels across (Quality::tinyCloudPixels; on the last target record() drew
  // into) whose copy the atlas holds, making the copies that are due within its per-frame limit, and imports the
  // atlas. A frame's second call finds the copies the first made current.
  void useTinyAtlas(engine::RenderGraph& graph, const glm::mat4& viewProjection,
                    const std::vector<clouds::api::VisibleCloud>& visible, clouds::api::FrameClouds& frame);
  void message(Severity severity, const std::string& text) const;

  ContextDesc desc;
  std::unique_ptr<engine::GpuContext> gpu;
  clouds::CloudQuality quality;
  std::unique_ptr<clouds::CloudsRenderer> renderer;
  std::unique_ptr<clouds::CloudTemporal> temporal;  // the view's history for temporal reprojection
  clouds::RenderScaleChoice renderScale;            // the view's, frame by frame
  std::unique_ptr<clouds::CloudShadowPass> shadows;
  std::unique_ptr<clouds::TinyCloudAtlas> tinyAtlas;
  std::map<uint64_t, clouds::api::CloudEntry> cloudsById;
  uint64_t nextId = 1;
  std::vector<std::unique_ptr<clouds::api::FrameSlot>> slots;
  clouds::api::DeferredRelease retired;
  uint64_t recordedFrames = 0;
  std::optional<uint64_t> begunFrame;  // the recordedFrames value beginFrame last prepared a slot for
  std::optional<uint64_t> updatedFrame;  // the recordedFrames value addCloudPasses last ran the work for
  bool shadowsOpen = false;  // recordShadows began a frame that record() has not ended yet
  uint32_t viewportWidth = 1920, viewportHeight = 1080;  // of the last record()'s target: LOD and tiny clouds count its pixels
  const clouds::api::FrameSlot* lastShadowSlot = nullptr;
  bool castsShadows = false;  // the host has asked for the shadow map: clouds out of view are lit to cast theirs
  double seconds = 0.0;
  // The time since the last frame's work (0 on the first and while the time stands still), and when that ran:
  // how far a cloud's density moves on in a frame (CloudInstance::addPasses).
  double frameSeconds = 0.0;
  std::optional<double> workSeconds;
  std::vector<PassTime> lastTimes;
  FrameStats lastStats;
};
