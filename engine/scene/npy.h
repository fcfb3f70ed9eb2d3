#pragma once
// NumPy .npy files (format 1.0 and 2.0, C order, little endian): what the
// simulation dumps and the renderer reads, so anyone can check the numbers
// with numpy.load.
#include <cstddef>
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
// Throws InputError naming the file and the problem (not .npy, unsupported
// dtype, Fortran order, truncated data).
NpyArray readNpy(const std::filesystem::path& file);

}  // namespace engine
