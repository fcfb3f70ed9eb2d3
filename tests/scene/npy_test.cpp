// .npy writing and reading, and clear errors for files that are not what they claim.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/core/input_error.h"
#include "engine/scene/npy.h"
#include "tests/support/expect_throw.h"

namespace engine {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name) { return fs::temp_directory_path() / ("vkclouds_npy_" + name); }

void expectError(const fs::path& file, const std::string& fragment) {
  testing_support::expectThrowContaining<InputError>([&] { readNpy(file); }, fragment);
}

TEST(Npy, RoundTripsFloatAndByteArrays) {
  NpyArray floats{"<f4", {2, 3, 4}, std::vector<std::byte>(24 * 4)};
  for (std::size_t i = 0; i < 24; ++i) {
    const float v = static_cast<float>(i) * 0.25f;
    std::memcpy(&floats.data[i * 4], &v, 4);
  }
  writeNpy(tempFile("f.npy"), floats);
  const NpyArray back = readNpy(tempFile("f.npy"));
  EXPECT_EQ(back.dtype, "<f4");
  EXPECT_EQ(back.shape, floats.shape);
  EXPECT_EQ(back.data, floats.data);
  // The header is padded so the data starts on a 64-byte boundary (format 1.0).
  EXPECT_EQ(fs::file_size(tempFile("f.npy")) % 64, (24u * 4u) % 64u);

  NpyArray bytes{"|u1", {5, 1, 1, 5}, std::vector<std::byte>(25, std::byte{1})};
  writeNpy(tempFile("u.npy"), bytes);
  EXPECT_EQ(readNpy(tempFile("u.npy")).shape, bytes.shape);
}

TEST(Npy, RejectsBadFiles) {
  std::ofstream(tempFile("text.npy")) << "not numpy";
  expectError(tempFile("text.npy"), "not a .npy file");
  expectError(tempFile("missing.npy"), "cannot open");

  NpyArray doubles{"<f4", {4}, std::vector<std::byte>(16)};
  writeNpy(tempFile("d.npy"), doubles);
  std::string content;
  {
    std::ifstream in(tempFile("d.npy"), std::ios::binary);
    content.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to, std::size_t cut = 0) {
    std::string changed = content;
    changed.replace(changed.find(from), from.size(), to);
    std::ofstream(tempFile(name), std::ios::binary).write(changed.data(), static_cast<std::streamsize>(changed.size() - cut));
    return tempFile(name);
  };
  expectError(variant("f8.npy", "<f4", "<f8"), "dtype '<f8' is not supported");
  expectError(variant("fortran.npy", "False", "True "), "C-order");
  expectError(variant("short.npy", "<f4", "<f4", 8), "truncated data");
}

}  // namespace
}  // namespace engine
