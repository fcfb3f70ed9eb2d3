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
  expectError(tempFile("missing.npy"), "no such file");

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

// A .npy file of format 1.0 (or 2.0 for headers of 64 KB and more) with `header` as it is and `dataBytes` zero bytes.
fs::path rawNpy(const std::string& name, const std::string& header, std::size_t dataBytes) {
  std::ofstream out(tempFile(name), std::ios::binary);
  const bool wide = header.size() >= 65536;
  out.write("\x93NUMPY", 6);
  out.put(wide ? 2 : 1).put(0);
  const auto length = static_cast<uint32_t>(header.size());
  for (int i = 0; i < (wide ? 4 : 2); ++i) out.put(static_cast<char>((length >> (8 * i)) & 0xff));
  out << header << std::string(dataBytes, '\0');
  return tempFile(name);
}

TEST(Npy, HeadersAreParsedStrictlyAndCheckedAgainstTheFileBeforeAnyAllocation) {
  const std::string ok = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }\n";
  EXPECT_EQ(readNpy(rawNpy("ok.npy", ok, 16)).shape, (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(readNpy(rawNpy("spaces.npy", "{ \"shape\":(4,),'descr':'<f4' ,'fortran_order':False}", 16)).shape,
            std::vector<std::size_t>{4}) << "any order, either quote, any spacing";
  expectError(rawNpy("long.npy", "{" + std::string(70000, ' ') + "}", 0), "a .npy header of 70002 bytes");
  expectError(rawNpy("huge.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (100000, 100000, 100000), }", 64),
              "needs 4000000000000000 bytes of data but the file has 64 (truncated data)");
  expectError(rawNpy("overflow.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (4294967296, 4294967296, 16), }", 64),
              "more than 2^64 bytes");
  expectError(rawNpy("negative.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (-3,), }", 12), "a negative dimension");
  expectError(rawNpy("digits.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::string(40, '9') + ",), }", 0),
              "more than 18 digits");
  expectError(rawNpy("unknown.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (1,), 'colour': 'red'}", 4),
              "unknown key 'colour'");
  expectError(rawNpy("twice.npy", "{'descr': '<f4', 'descr': '<f4', 'fortran_order': False, 'shape': (1,)}", 4),
              "key 'descr' given twice");
  expectError(rawNpy("noshape.npy", "{'descr': '<f4', 'fortran_order': False}", 4), "lacks 'shape'");
  expectError(rawNpy("trailing.npy", ok, 20), "needs 16 bytes of data but the file has 20");
  testing_support::expectThrowContaining<InputError>([&] { readNpy(rawNpy("limit.npy", ok, 16), 8); },
                                                     "16 bytes of data, more than the 8 it may hold here");
}

}  // namespace
}  // namespace engine
