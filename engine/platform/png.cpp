#include "engine/platform/png.h"

// Debian builds stb as a shared library (libstb), so no *_IMPLEMENTATION here.
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "engine/core/input_error.h"
#include "engine/platform/file_output.h"

namespace engine {

void writePng(const std::filesystem::path& file, const Rgba8Image& image) {
  if (image.pixels.size() != std::size_t{image.width} * image.height * 4)
    throw std::invalid_argument("writePng: pixel count does not match the size");
  const int stride = static_cast<int>(image.width * 4);
  std::vector<std::byte> encoded;
  auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<const std::byte*>(data);
    static_cast<std::vector<std::byte>*>(context)->insert(static_cast<std::vector<std::byte>*>(context)->end(), bytes,
                                                           bytes + size);
  };
  if (!stbi_write_png_to_func(append, &encoded, static_cast<int>(image.width), static_cast<int>(image.height), 4,
                              image.pixels.data(), stride))
    throw InputError("cannot encode PNG '" + file.string() + "'");
  writeFileAtomically(file, encoded);
}

Rgba8Image readPng(const std::filesystem::path& file) {
  int width = 0, height = 0, components = 0;
  stbi_uc* data = stbi_load(file.string().c_str(), &width, &height, &components, 4);
  if (!data) throw InputError("cannot read PNG '" + file.string() + "': " + stbi_failure_reason());
  Rgba8Image image{static_cast<uint32_t>(width), static_cast<uint32_t>(height),
                   std::vector<uint8_t>(data, data + std::size_t(width) * height * 4)};
  stbi_image_free(data);
  return image;
}

}  // namespace engine
