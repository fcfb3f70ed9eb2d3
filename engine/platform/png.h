#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace engine {

struct Rgba8Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // rows top to bottom, 4 bytes a pixel
};

// Throws InputError naming the file when it cannot be written or read.
void writePng(const std::filesystem::path& file, const Rgba8Image& image);
Rgba8Image readPng(const std::filesystem::path& file);

}  // namespace engine
