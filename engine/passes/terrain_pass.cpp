#include "engine/passes/terrain_pass.h"

#include <cstddef>

#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/transfer.h"
#include "engine/passes/engine_shaders.h"
#include "engine/passes/sky_background.h"
#include "engine/scene/gpu_mesh.h"
#include "shared/engine_interface.h"

namespace engine {

namespace {

GraphicsPipelineDesc terrainPipeline(VkCullModeFlags cullMode) {
  GraphicsPipelineDesc desc;
  desc.name = cullMode == VK_CULL_MODE_NONE ? "terrain double-sided" : "terrain";
  desc.vertexSpirv = engineShader("terrain.vert");
  desc.fragmentSpirv = engineShader("terrain.frag");
  desc.pushConstantSize = sizeof(shared::TerrainPush);
  desc.vertexLayout.stride = sizeof(Vertex);
  desc.vertexLayout.attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
      {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, color)},
  };
  desc.colorFormats = {kHdrFormat};
  desc.depthFormat = kDepthFormat;
  desc.depthTest = true;
  desc.depthWrite = true;
  desc.cullMode = cullMode;
  return desc;
}

}  // namespace

// lavapipe is triangle-bound: culling drops the fifth of a heightfield that faces away.
TerrainPass::TerrainPass(GpuContext& context)
    : singleSided_(context, terrainPipeline(VK_CULL_MODE_BACK_BIT)),
      doubleSided_(context, terrainPipeline(VK_CULL_MODE_NONE)),
      fullSun_(context, ImageDesc::image2D(1, 1, VK_FORMAT_R8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT),
               "full sun"),
      visibilitySampler_(createSampler(context,
                                       {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER,
                                        0.0f, VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE},
                                       "sun visibility")) {
  const std::byte white[] = {std::byte{255}};
  uploadToImage(context, fullSun_, white, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

const Pipeline& TerrainPass::pipelineFor(const Material& material) const {
  const uint32_t textured = material.baseColorTexture >= 0 ? 1u : 0u;
  return material.doubleSided ? doubleSided_.get({1u, textured}) : singleSided_.get({0u, textured});
}

TerrainPass::Output TerrainPass::add(RenderGraph& graph, const Frame& frame) const {
  std::vector<uint32_t> drawOrder;
  if (frame.mesh != nullptr) drawOrder = visibleFrontToBack(frame.mesh->primitives(), frame.mesh->lodGroups(), frame.view);
  // Pipelines created before recording, not while the device waits; once per run of one material (terrain has one).
  const Material* previous = nullptr;
  for (uint32_t index : drawOrder) {
    const Material& material = frame.mesh->materials()[frame.mesh->primitives()[index].material];
    if (&material != previous) pipelineFor(material);
    previous = &material;
  }
  const VkExtent2D extent = frame.extent;
  return graph.addPass<Output>(
      "terrain and sky",
      [&](PassBuilder& b, Output& out) {
        if (frame.sunVisibility.valid()) b.read(frame.sunVisibility, Access::FragmentSampled);
        out.color = b.colorAttachment(b.createImage("hdr", ImageDesc::image2D(extent.width, extent.height, kHdrFormat)),
                                      LoadOp::Clear);
        out.depth = b.depthAttachment(b.createImage("depth", ImageDesc::image2D(extent.width, extent.height, kDepthFormat)),
                                      LoadOp::Clear, 0.0f);
      },
      [this, mesh = frame.mesh, uniforms = frame.uniforms, sky = frame.sky, visibility = frame.sunVisibility,
       drawOrder = std::move(drawOrder)](const PassResources& r, const Output&, VkCommandBuffer cmd) {
        const VkImageView sunVisibility = visibility.valid() ? r.view(visibility) : fullSun_.view();
        if (!drawOrder.empty()) drawMesh(cmd, *mesh, uniforms, sunVisibility, drawOrder);
        if (sky != nullptr) sky->draw(cmd, uniforms);
      });
}

void TerrainPass::drawMesh(VkCommandBuffer cmd, const GpuMesh& mesh, VkBuffer uniforms, VkImageView sunVisibility,
                           const std::vector<uint32_t>& drawOrder) const {
  const VkDeviceSize offset = 0;
  const VkBuffer vertices = mesh.vertexBuffer();
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
  vkCmdBindIndexBuffer(cmd, mesh.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
  const Material* bound = nullptr;
  for (uint32_t index : drawOrder) {
    const Primitive& primitive = mesh.primitives()[index];
    const Material& material = mesh.materials()[primitive.material];
    if (&material != bound) {  // terrain chunks share one material: bind it once
      const Pipeline& pipeline = pipelineFor(material);
      pipeline.bind(cmd);
      DescriptorWriter(pipeline)
          .buffer(0, uniforms)
          .image(1, mesh.textureView(material), mesh.sampler())
          .image(2, sunVisibility, visibilitySampler_.get())
          .push(cmd);
      pipeline.push(cmd, shared::TerrainPush{material.baseColorFactor});
      bound = &material;
    }
    vkCmdDrawIndexed(cmd, primitive.indexCount, 1, primitive.firstIndex, 0, 0);
  }
}

}  // namespace engine
