#pragma once
// One cloud's light volume, persistent across frames, and its render-graph
// adapter: the sweep runs only when the sun moved, the optics changed, or the
// density changed and the update interval has passed; a static cloud under a
// still sun costs nothing per frame.
#include <optional>
#include <string>

#include "engine/gpu/buffer.h"
#include "engine/gpu/device_handle.h"
#include "engine/gpu/image.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/light/light_gpu.h"

namespace clouds {

struct LightSettings {
  double resolutionScale = 0.5;  // of the density grid: 1, 1/2 or 1/4
  double updateInterval = 0.1;   // seconds between updates while the density changes; 0: every frame
  // Rays write the light image; the per-slice baseline a buffer copied into it.
  LightSweepMethod method = LightSweepMethod::Rays;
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
    float densityBlend = 1.0f;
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
  };
  // The light image for this frame (imported; a new version when it was
  // swept). With `mayUpdate` false it sweeps only if it never did (a
  // scheduler deferred it; the changes wait for a later frame).
  engine::ImageHandle addPasses(engine::RenderGraph& graph, const Inputs& inputs, bool mayUpdate = true);
  // Whether addPasses would sweep, given what changed since the last frame.
  bool needsUpdate(const Inputs& inputs) const;
  bool lit() const { return last_.has_value(); }
  // The light image as the last sweep left it (valid to sample once lit()), with no pass added.
  engine::ImageHandle importImage(engine::RenderGraph& graph);
  uint64_t sweeps() const { return sweeps_; }  // since creation

  const GridSize& size() const { return size_; }
  // Between frames: a channel of the light volume, x fastest: the light the march uses (with the shadow of
  // the clouds between this one and the sun), the cloud's own share (what it casts), or its visibility (the
  // escape model's; 0 in the octaves model).
  enum class LightChannel { Light = 0, OwnShare = 1, Visibility = 2 };
  std::vector<float> read(LightChannel channel = LightChannel::Light);

 private:
  // The escape model's visibility into the swept image's third channel.
  engine::ImageHandle addVisibility(engine::RenderGraph& graph, engine::ImageHandle image, const Inputs& inputs);

  engine::GpuContext& context_;
  const LightSweepKernel& kernel_;
  LightSettings settings_;
  std::string name_;
  GridSize size_;
  // Per slice only: the sweep's float pairs, and an RG32F view it reads the previous slice through.
  std::optional<engine::Buffer> buffer_;
  engine::DeviceHandle<VkBufferView> bufferTexels_;
  engine::ResourceState bufferTracking_;
  engine::Image image_;
  engine::ResourceState imageTracking_;
  std::optional<Inputs> last_;  // what the current light was computed from
  bool densityChangedSince_ = false;
  uint64_t sweeps_ = 0;
};

}  // namespace clouds
