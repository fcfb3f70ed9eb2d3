#pragma once
// NumPy .npy files (format 1.0 and 2.0, C order, little endian): what the
// simulation dumps and the renderer reads, so anyone can check the numbers
// with numpy.load.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace engine {

struct NpyArray {
  std::string dtype;               // "|u1" (uint8) or "<f4" (float32)
  std::vector<std::size_t> shape;  // C order
  std::vector<std::byte> data;

  std::size_t elements() const;
};

// Throws InputError naming the file when it cannot be written.
void writeNpy(const std::filesystem::path& file, const NpyArray& array);
// float32 values of `shape` (C order); the same errors.
void writeNpyFloats(const std::filesystem::path& file, std::vector<std::size_t> shape, const std::vector<float>& values);
// The longest header readNpy takes (numpy writes a few hundred bytes).
inline constexpr std::size_t kMaxNpyHeader = 16384;

// Throws InputError naming the file and the problem (not .npy, a bad header,
// unsupported dtype, Fortran order, a shape that does not match the file's
// size, more than `maxBytes` of data), all before the data is allocated.
NpyArray readNpy(const std::filesystem::path& file, std::size_t maxBytes = SIZE_MAX);

}  // namespace engine
