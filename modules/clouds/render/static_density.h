#pragma once
// A fixed density volume (e.g. `sky_scene --density file.npy`) in the same
// form a simulation produces: a density pair image with previous = current,
// uploaded once. It adds no pass to any frame.
#include <string>
#include <vector>

#include "engine/gpu/image.h"
#include "engine/graph/render_graph.h"
#include "modules/clouds/sim/cloud_simulation.h"

namespace clouds {

class StaticDensity {
 public:
  StaticDensity(engine::GpuContext& context, const GridSize& size, const std::vector<float>& density, std::string name);
  DensityFrame addPasses(engine::RenderGraph& graph);
  const GridSize& size() const { return size_; }
  // The pair image, in SHADER_READ_ONLY_OPTIMAL, for kernels recorded outside a graph (tests, benchmarks).
  const engine::Image& pairImage() const { return image_; }

 private:
  GridSize size_;
  std::string name_;
  engine::Image image_;
  engine::ResourceState tracking_;
  SupportGrid supportGrid_;
  engine::Buffer support_;
  engine::DeviceHandle<VkBufferView> supportTexels_;
  engine::ResourceState supportTracking_;
  VoxelBox content_;
};

}  // namespace clouds
