#pragma once
// One cloud's light volume, persistent across frames, and its render-graph
// adapter: the sweep runs only when the sun moved, the optics changed, or the
// density changed and the update interval has passed; a static cloud under a
// still sun costs nothing per frame.
#include <array>
#include <optional>
#include <string>

#include "engine/gpu/buffer.h"
#include "engine/gpu/device_handle.h"
#include "engine/gpu/image.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/light/light_gpu.h"

namespace clouds {

// A light update's estimated costs by part (lightPassEstimates gives them from the render layer's WorkCost): what a
// spread update shares its frames out by.
struct LightPassCosts {
  double raysMs = 0.0, visibilityPassMs = 0.0, ordersPassMs = 0.0;
  // What an update's passes after its rays cost, and their share of the update (0 without estimates).
  double passesMs(uint32_t visibilityPasses, uint32_t ordersPasses) const {
    return visibilityPasses * visibilityPassMs + ordersPasses * ordersPassMs;
  }
  double passesShare(uint32_t visibilityPasses, uint32_t ordersPasses) const;
};

// The frames of a spread update of `frames` that its passes after the rays take (the rays take the rest, a range of
// their steps a frame): the passes' share of the estimated cost, at least 1 and at most what their parts can fill,
// leaving the rays one; 0 without passes.
uint32_t passFramesOf(uint32_t frames, const LightPassCosts& costs, uint32_t visibilityPasses, uint32_t ordersPasses,
                      const GridSize& lightSize);
// The parts of its columns (columnRows) a pass estimated at `passMs` is recorded in so that each costs about
// `partMs`: 1 to columnRowGroups; 1 without estimates.
uint32_t columnPartsFor(double passMs, double partMs, const GridSize& lightSize);
// The same for each axis pass of an orders iteration, `ordersPassMs` their mean (LightPassCosts): the z pass, the
// costliest (kOrdersPassWeights), takes the most.
ColumnParts ordersPartsFor(double ordersPassMs, double partMs, const GridSize& lightSize);

struct LightSettings {
  double resolutionScale = 0.5;  // of the density grid: 1, 1/2 or 1/4
  double updateInterval = 0.1;   // seconds between updates while the density changes; 0: every frame
  // Rays write the light image; the per-slice baseline a buffer copied into it.
  LightSweepMethod method = LightSweepMethod::Rays;
  // The frames an update is spread over once the cloud is lit (rays only; 1: all in one frame). A second
  // light image takes the update a share a frame while the march samples the last complete one, which it
  // replaces on the update's last frame: no frame carries a whole update, and the light lags that many frames.
  // An edit (the optics, the box, the orientation) is whole at once.
  uint32_t updateFrames = 1;
  // The orders model's iterations of its scattering orders an update takes on from the last (light_orders.h; a
  // first light and an edit take firstLightOrders): more, and the light follows a changing cloud sooner.
  uint32_t ordersPerUpdate = 1;
  // A spread update gives the passes after its rays (the visibility's and the orders') their share of its cost in
  // frames, and records a pass of more than about a quarter of a frame's share of them in parts of its columns
  // (none estimated: the passes take one frame, each whole).
  LightPassCosts costs;
};

class CloudLight {
 public:
  CloudLight(engine::GpuContext& context, const LightSweepKernel& kernel, const GridSize& densitySize,
             const LightSettings& settings, std::string name);

  // The light arriving from outside the box: a sun-space map (shadowMapFrame's
  // worldToMap) of what the clouds between this one and the sun let through.
  struct Sunlit {
    engine::ImageHandle map;  // sampled in compute
    glm::dmat4 worldToMap{1.0};
  };
  struct Inputs {
    engine::ImageHandle densityPairs;  // sampled in compute
    float densityBlend = 1.0f;         // this frame's
    bool densityChanged = false;       // since the last frame
    glm::dvec3 boxSize{1.0};
    glm::dvec3 sunDirection{0.0, 1.0, 0.0};
    Scattering scattering;
    double seconds = 0.0;
    double intervalScale = 1.0;  // the update interval is this many times the settings' (level of detail)
    glm::dvec3 boxMin{0.0};      // the box in the world, where the sunlit map is read
    uint32_t orientation = 0;    // of the density in the box (cloud_orientation.h); the light lies along the world's axes
    std::optional<Sunlit> sunlit;  // none: the light entering the box is 1
    // Changes when what shadows the cloud does (other clouds' lights, or which
    // clouds): the light then sweeps again once the update interval has passed.
    uint64_t sunlitVersion = 0;
    // How fast densityBlend moves (the CA's steps a second while its clock runs; 0 when it stands still) and the
    // last frame's length: the light computes the density as it will be while the light is shown (blendToLight).
    double blendPerSecond = 0.0;
    double frameSeconds = 0.0;
  };
  // What a call to addPasses may run besides a first light (which runs whenever there is none): a due update
  // and a spread update's next share (Update); only the share (Continue: a scheduler deferred the update, whose
  // changes wait for a later frame); nothing (SampleOnly: a second call in the same frame, which imports what the
  // march samples: a spread update goes on once a frame).
  enum class Allow { Update, Continue, SampleOnly };
  // What the march samples: the light image, and the orders model's sky orders (kSkyOrdersFormat); in the other
  // models `sky` is the light image again (bound, never read).
  struct Images {
    engine::ImageHandle light, sky;
  };
  // This frame's (imported; a new version when it was swept).
  Images addPasses(engine::RenderGraph& graph, const Inputs& inputs, Allow allow = Allow::Update);
  // Whether addPasses would start an update, given what changed since the last frame (false while a spread
  // update is under way: addPasses goes on with it whatever the inputs).
  bool needsUpdate(const Inputs& inputs) const;
  bool updating() const { return staged_.has_value(); }
  // The frames the next update takes: 1 for a first light, else the settings' spread.
  uint32_t framesPerUpdate() const { return lit() && images_.size() == 2 ? settings_.updateFrames : 1u; }
  bool lit() const { return last_.has_value(); }
  uint32_t updateFrames() const { return settings_.updateFrames; }  // an update's, once lit
  uint32_t ordersPerUpdate() const { return settings_.ordersPerUpdate; }
  // The light image as the last sweep left it (valid to sample once lit()), with no pass added.
  engine::ImageHandle importImage(engine::RenderGraph& graph);
  uint64_t sweeps() const { return sweeps_; }  // completed updates since creation

  const GridSize& size() const { return size_; }
  LightSweepMethod method() const { return settings_.method; }
  // Between frames: a channel of the light volume, x fastest: the light the march uses (with the shadow of
  // the clouds between this one and the sun), the cloud's own share (what it casts), its visibility (the
  // escape and orders models'; 0 in the octaves model), or the orders model's scattering orders X (which take
  // the light's place in the image's first channel: those models march with its log2, the fourth).
  // The sky's scattering orders X_sky (the orders model's, in an image of their own).
  enum class LightChannel { Light, OwnShare, Visibility, Orders, SkyOrders };
  std::vector<float> read(LightChannel channel = LightChannel::Light);

 private:
  // The escape model's visibility into the swept image's third channel, and the orders model's scattering orders
  // into its first and the front sky image.
  Images addVisibility(engine::RenderGraph& graph, engine::ImageHandle image, const Inputs& inputs, uint32_t orderIterations);
  // `light` and, in the orders model, the front sky image as they stand.
  Images sampled(engine::RenderGraph& graph, engine::ImageHandle light);
  bool holdsOrders() const { return last_ && last_->scattering.multiple.model == ScatteringModel::Orders; }
  // Sky image `index`, the images made at the orders model's first update (one a light image).
  engine::ImageHandle importSky(engine::RenderGraph& graph, uint32_t index);
  // The visibility passes' scratch buffer, made at the escape model's first update, in the graph (once a graph: a
  // second import would be a resource of its own); the orders' buffer likewise.
  engine::BufferHandle importScratch(engine::RenderGraph& graph);
  engine::BufferHandle importOrders(engine::RenderGraph& graph);
  // The orders' iterations the update starting now takes (0 but in the orders model; firstLightOrders for a first
  // light and an edit), before last_ takes its inputs; and their parameters, which mark the orders
  // started (the next update goes on from what this one leaves).
  uint32_t orderIterations(const Inputs& inputs) const;
  LightOrdersKernel::Params ordersParams(const Inputs& inputs);
  engine::ImageHandle importImage(engine::RenderGraph& graph, uint32_t index);
  // Whether the optics, the box or the orientation changed since the last update: an edit, which is whole at once.
  bool edited(const Inputs& inputs) const;
  // A spread update (cloud_light_stages.cpp): this frame's share of its work units, ranges of the rays' steps
  // then the visibility's passes, into the image that is not the front; the front's handle (imported once a
  // graph), or the new light's on the update's last frame.
  struct Staged {
    LightSweepParams params;  // the sun, box and optics it started with (the density each frame's own)
    uint32_t rayUnits = 0, units = 0, done = 0, framesLeft = 0;  // rays' ranges, all units, units done, frames left
    uint32_t frames = 0;                                          // the update's, all told
    uint32_t visibilityUnits = 0;  // after the rays: the visibility's passes, then the orders' up to `units`
    LightOrdersKernel::Params orders;
    ColumnParts visibilityParts, ordersParts;  // the units the visibility's passes and an orders iteration's are recorded in
  };
  Staged plannedStages(const LightSweepParams& params, const Inputs& inputs, uint32_t orderIterations);
  // The density blend an update of `frames` frames computes with (`inputs` this frame's, a share's or a whole
  // update's): the density as it will be midway through the frames that show the light, from the update's last
  // frame until the next update's, and at most the CA's next state. Reading it as the update's frames had it, the
  // light lagged the march by half the update interval and more, which darkened a thinning cloud's single
  // scattering by up to 8% at 0.1 s (docs/clouds_rendering.md, "Spreading a light update").
  float blendToLight(const Inputs& inputs, uint32_t frames) const;
  Images addStage(engine::RenderGraph& graph, const Inputs& inputs, engine::ImageHandle front);

  engine::GpuContext& context_;
  const LightSweepKernel& kernel_;
  LightSettings settings_;
  std::string name_;
  GridSize size_;
  uint32_t stepSamples_;  // a sweep step's density samples (lightStepSamples)
  // Per slice only: the sweep's float pairs, and an RG32F view it reads the previous slice through.
  std::optional<engine::Buffer> buffer_;
  engine::DeviceHandle<VkBufferView> bufferTexels_;
  engine::ResourceState bufferTracking_;
  std::vector<engine::Image> images_;  // [front_]: what the march samples; a second one with updateFrames > 1
  std::array<engine::ResourceState, 2> tracking_{};
  std::vector<engine::Image> skyImages_;  // beside images_, once the orders model has run
  std::array<engine::ResourceState, 2> skyTracking_{};
  uint32_t front_ = 0;
  std::optional<Staged> staged_;
  std::optional<engine::Buffer> carry_;  // a spread update's rays' light between frames (LightTarget::carry)
  engine::ResourceState carryTracking_;
  std::optional<VisibilityScratch> scratch_;
  engine::ResourceState scratchTracking_;
  std::optional<OrdersBuffer> orders_;
  engine::ResourceState ordersTracking_;
  bool ordersStarted_ = false;  // the orders' buffer holds an earlier update's X
  std::optional<Inputs> last_;  // what the current light was computed from
  bool densityChangedSince_ = false;
  uint64_t sweeps_ = 0;
};

}  // namespace clouds
