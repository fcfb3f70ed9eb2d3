#include "engine/scene/gltf_materials.h"

#include <tiny_gltf.h>

namespace engine {

std::vector<TextureData> loadTextures(const tinygltf::Model& model, const Warn& warn) {
  std::vector<TextureData> textures;
  for (const tinygltf::Texture& texture : model.textures) {
    TextureData data;
    data.name = texture.name;
    if (texture.source < 0 || static_cast<std::size_t>(texture.source) >= model.images.size()) {
      warn("texture '" + texture.name + "' has no image; it reads as white");
    } else {
      const tinygltf::Image& image = model.images[texture.source];
      if (image.image.empty() || image.width <= 0 || image.height <= 0 || (image.bits != 8 && image.bits != 16)) {
        warn("image '" + image.name + "' (" + image.uri + ") could not be decoded; it reads as white");
      } else {
        data.width = static_cast<uint32_t>(image.width);
        data.height = static_cast<uint32_t>(image.height);
        data.rgba.resize(std::size_t{data.width} * data.height * 4);
        const int bytes = image.bits / 8;
        for (std::size_t p = 0; p < std::size_t{data.width} * data.height; ++p)
          for (int c = 0; c < 4; ++c) {
            // Take the high byte of 16-bit channels; missing channels: grey for colour, opaque alpha.
            const bool present = c < image.component;
            const std::size_t at = (p * image.component + c) * bytes + (bytes - 1);
            data.rgba[p * 4 + c] = present ? image.image[at] : (c == 3 ? 255 : data.rgba[p * 4]);
          }
      }
    }
    if (data.rgba.empty()) data = TextureData{texture.name, 1, 1, {255, 255, 255, 255}};
    textures.push_back(std::move(data));
  }
  return textures;
}

std::vector<Material> loadMaterials(const tinygltf::Model& model, std::size_t textureCount, const Warn& warn) {
  std::vector<Material> materials = {Material{"default", glm::vec4(1.0f), -1}};
  for (const tinygltf::Material& material : model.materials) {
    const auto& pbr = material.pbrMetallicRoughness;
    Material out;
    out.name = material.name;
    out.doubleSided = material.doubleSided;
    out.baseColorFactor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
    const int texture = pbr.baseColorTexture.index;
    if (texture >= 0 && static_cast<std::size_t>(texture) < textureCount) {
      out.baseColorTexture = texture;
      if (pbr.baseColorTexture.texCoord != 0)
        warn("material '" + material.name + "' samples TEXCOORD_" + std::to_string(pbr.baseColorTexture.texCoord) +
             "; vkclouds reads TEXCOORD_0 instead");
    } else if (texture >= 0) {
      warn("material '" + material.name + "' names texture " + std::to_string(texture) + ", which does not exist");
    }
    materials.push_back(out);
  }
  return materials;
}

}  // namespace engine
