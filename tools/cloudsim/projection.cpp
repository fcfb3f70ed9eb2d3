#include "tools/cloudsim/projection.h"

#include <algorithm>
#include <cmath>

namespace cloudsim {

engine::Rgba8Image sideProjection(const clouds::GridSize& size, const std::vector<float>& density, int scale) {
  const auto s = static_cast<uint32_t>(scale);
  engine::Rgba8Image image{size.x * s, size.y * s, std::vector<uint8_t>(std::size_t{size.x} * s * size.y * s * 4)};
  // Optical depth per cell chosen so a cloud 20 cells thick is nearly opaque.
  const float extinction = 0.15f;
  for (uint32_t y = 0; y < size.y; ++y)
    for (uint32_t x = 0; x < size.x; ++x) {
      float column = 0.0f;
      for (uint32_t z = 0; z < size.z; ++z) column += density[size.index(x, y, z)];
      const float alpha = 1.0f - std::exp(-extinction * column);
      const float sky[3] = {0.35f, 0.55f, 0.85f};
      for (uint32_t dy = 0; dy < s; ++dy)
        for (uint32_t dx = 0; dx < s; ++dx) {
          const std::size_t row = (size.y - 1 - y) * s + dy;  // up is up
          uint8_t* p = &image.pixels[(row * image.width + x * s + dx) * 4];
          for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(std::lround(255.0f * (sky[c] + (1.0f - sky[c]) * alpha)));
          p[3] = 255;
        }
    }
  return image;
}

engine::Rgba8Image horizontalStrip(const std::vector<engine::Rgba8Image>& tiles, uint32_t gap) {
  uint32_t width = 0, height = 0;
  for (const engine::Rgba8Image& tile : tiles) {
    width += tile.width + gap;
    height = std::max(height, tile.height);
  }
  engine::Rgba8Image strip{width - gap, height, std::vector<uint8_t>(std::size_t{width - gap} * height * 4, 255)};
  uint32_t left = 0;
  for (const engine::Rgba8Image& tile : tiles) {
    for (uint32_t y = 0; y < tile.height; ++y)
      std::copy_n(&tile.pixels[std::size_t{y} * tile.width * 4], tile.width * 4, &strip.pixels[(std::size_t{y} * strip.width + left) * 4]);
    left += tile.width + gap;
  }
  return strip;
}

}  // namespace cloudsim
