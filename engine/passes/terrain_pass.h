#pragma once
// Terrain: forward Lambert shading from the sun plus sky ambient and aerial
// perspective, with a reversed-Z depth buffer, then the sky where the terrain
// left the depth clear. The first pass of a frame: it creates the HDR target.
#include "engine/gpu/device_handle.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/pipeline_variants.h"
#include "engine/graph/render_graph.h"
#include "engine/passes/frame_formats.h"
#include "engine/scene/frustum.h"

namespace engine {

class GpuMesh;
class SkyBackground;
struct Material;

class TerrainPass {
 public:
  struct Output {
    ImageHandle color;
    ImageHandle depth;  // reversed Z: 0 where nothing was drawn
  };

  // What one frame's pass draws.
  struct Frame {
    VkExtent2D extent{};
    const GpuMesh* mesh = nullptr;        // null: no terrain, only the sky (or the clear colour)
    VkBuffer uniforms = VK_NULL_HANDLE;   // the frame's FrameUniforms
    ViewPoint view;                       // for culling and the choice of levels of detail
    const SkyBackground* sky = nullptr;   // drawn after the terrain, where nothing was drawn
    // Optional: the sun's visibility on the ground (R channel, 1 = full sun), mapped by
    // FrameUniforms::sunShadowMatrix; without it every point sees the sun.
    ImageHandle sunVisibility;
  };

  explicit TerrainPass(GpuContext& context);
  // Primitives outside the view are not drawn, levels of detail are chosen
  // by screen coverage, and the rest are drawn nearest first.
  Output add(RenderGraph& graph, const Frame& frame) const;

 private:
  void drawMesh(VkCommandBuffer cmd, const GpuMesh& mesh, VkBuffer uniforms, VkImageView sunVisibility,
                const std::vector<uint32_t>& drawOrder) const;
  const Pipeline& pipelineFor(const Material& material) const;

  PipelineVariants<GraphicsPipelineDesc> singleSided_;  // back faces culled
  PipelineVariants<GraphicsPipelineDesc> doubleSided_;  // for glTF doubleSided materials
  Image fullSun_;  // 1x1 white: the visibility map of a frame without one
  DeviceHandle<VkSampler> visibilitySampler_;  // linear, white beyond the map
};

}  // namespace engine
