#pragma once
// A MeshData uploaded to the GPU: vertex and index buffers, one mip-mapped
// sRGB texture per glTF texture (plus a white one for untextured materials).
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/device_handle.h"
#include "engine/gpu/image.h"
#include "engine/scene/mesh.h"

namespace engine {

class GpuContext;

class GpuMesh {
 public:
  GpuMesh(GpuContext& context, const MeshData& mesh, const std::string& name);

  VkBuffer vertexBuffer() const { return vertices_.get(); }
  VkBuffer indexBuffer() const { return indices_.get(); }
  const std::vector<Primitive>& primitives() const { return primitives_; }
  const std::vector<Material>& materials() const { return materials_; }
  const std::vector<LodGroup>& lodGroups() const { return lodGroups_; }
  // The texture a material samples (white when it has none).
  VkImageView textureView(const Material& material) const;
  VkSampler sampler() const { return sampler_.get(); }

 private:
  Buffer vertices_;
  Buffer indices_;
  std::vector<Primitive> primitives_;
  std::vector<Material> materials_;
  std::vector<LodGroup> lodGroups_;
  std::vector<Image> textures_;
  Image white_;
  DeviceHandle<VkSampler> sampler_;
};

}  // namespace engine
