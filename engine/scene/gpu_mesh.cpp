#include "engine/scene/gpu_mesh.h"

#include <stdexcept>

#include "engine/gpu/context.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/transfer.h"

namespace engine {
namespace {

Image uploadTexture(GpuContext& context, const TextureData& texture, const std::string& name) {
  ImageDesc desc = ImageDesc::image2D(texture.width, texture.height, VK_FORMAT_R8G8B8A8_SRGB,
                                      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  desc.mipLevels = fullMipCount(texture.width, texture.height);
  Image image(context, desc, name);
  uploadToImage(context, image, std::as_bytes(std::span(texture.rgba)), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, true);
  return image;
}

}  // namespace

GpuMesh::GpuMesh(GpuContext& context, const MeshData& mesh, const std::string& name)
    : primitives_(mesh.primitives), materials_(mesh.materials), lodGroups_(mesh.lodGroups) {
  if (mesh.vertices.empty() || mesh.indices.empty()) throw std::invalid_argument("mesh '" + name + "' is empty");
  vertices_ = Buffer(context, {mesh.vertices.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT},
                     name + " vertices");
  uploadToBuffer(context, vertices_, std::as_bytes(std::span(mesh.vertices)));
  indices_ = Buffer(context, {mesh.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT},
                    name + " indices");
  uploadToBuffer(context, indices_, std::as_bytes(std::span(mesh.indices)));
  for (std::size_t t = 0; t < mesh.textures.size(); ++t)
    textures_.push_back(uploadTexture(context, mesh.textures[t], name + " texture " + std::to_string(t) + " " + mesh.textures[t].name));
  white_ = uploadTexture(context, TextureData{"white", 1, 1, {255, 255, 255, 255}}, name + " white");
  sampler_ = createSampler(context, {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT},
                           name + " sampler");
}

VkImageView GpuMesh::textureView(const Material& material) const {
  return material.baseColorTexture >= 0 ? textures_[material.baseColorTexture].view() : white_.view();
}

}  // namespace engine
