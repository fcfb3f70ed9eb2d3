#pragma once
// What the fuzz targets share: the input as a file (the loaders read paths),
// and the rule that a loader may refuse an input only with InputError.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace fuzz {

// The input written to a file of this process's own, with `extension` (the loaders tell formats apart by it).
inline std::filesystem::path asFile(const uint8_t* data, std::size_t size, const std::string& extension) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("vkclouds-fuzz-" + std::to_string(::getpid()) + extension);
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (out == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, out) != size) std::abort();
  std::fclose(out);
  return file;
}

}  // namespace fuzz
