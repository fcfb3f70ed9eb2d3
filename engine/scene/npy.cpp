#include "engine/scene/npy.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "engine/core/input_error.h"
#include "engine/platform/file_input.h"
#include "engine/platform/file_output.h"
#include "engine/scene/npy_header.h"

namespace engine {
namespace {

constexpr char kMagic[] = "\x93NUMPY";

std::size_t itemSize(const std::string& dtype) {
  if (dtype == "|u1" || dtype == "<u1") return 1;
  if (dtype == "<f4") return 4;
  return 0;
}

}  // namespace

std::size_t NpyArray::elements() const {
  std::size_t count = 1;
  for (std::size_t d : shape) count *= d;
  return count;
}

void writeNpy(const std::filesystem::path& file, const NpyArray& array) {
  if (array.data.size() != array.elements() * itemSize(array.dtype))
    throw std::invalid_argument("writeNpy: data size does not match shape and dtype");
  std::string shape = "(";
  for (std::size_t d : array.shape) shape += std::to_string(d) + ", ";
  if (array.shape.size() > 1) shape.resize(shape.size() - 2);
  shape += ")";
  std::string header = "{'descr': '" + array.dtype + "', 'fortran_order': False, 'shape': " + shape + ", }";
  // Magic (6) + version (2) + length (2) + header, padded with spaces to a multiple of 64, ending in \n.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  const auto length = static_cast<uint16_t>(header.size());
  std::vector<std::byte> bytes;
  auto put = [&](const void* data, std::size_t size) {
    const auto* b = static_cast<const std::byte*>(data);
    bytes.insert(bytes.end(), b, b + size);
  };
  const char version[4] = {1, 0, static_cast<char>(length & 0xff), static_cast<char>(length >> 8)};
  put(kMagic, 6);
  put(version, 4);
  put(header.data(), header.size());
  put(array.data.data(), array.data.size());
  writeFileAtomically(file, bytes);
}

void writeNpyFloats(const std::filesystem::path& file, std::vector<std::size_t> shape, const std::vector<float>& values) {
  NpyArray array{"<f4", std::move(shape), std::vector<std::byte>(values.size() * sizeof(float))};
  std::memcpy(array.data.data(), values.data(), array.data.size());
  writeNpy(file, array);
}

NpyArray readNpy(const std::filesystem::path& file, std::size_t maxBytes) {
  const std::string name = "'" + file.string() + "'";
  const uintmax_t fileBytes = requireRegularFile(file, ".npy file");  // a FIFO would block the read
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open the file");
  char prefix[8];
  if (!in.read(prefix, 8) || std::memcmp(prefix, kMagic, 6) != 0) throw InputError(name + ": not a .npy file");
  const int major = static_cast<unsigned char>(prefix[6]);
  uint32_t headerLength = 0;
  unsigned char lengthBytes[4] = {0, 0, 0, 0};
  const int lengthSize = major == 1 ? 2 : 4;
  if (major < 1 || major > 3 || !in.read(reinterpret_cast<char*>(lengthBytes), lengthSize))
    throw InputError(name + ": unsupported .npy version " + std::to_string(major));
  for (int i = 0; i < lengthSize; ++i) headerLength |= uint32_t{lengthBytes[i]} << (8 * i);
  if (headerLength > kMaxNpyHeader)
    throw InputError(name + ": a .npy header of " + std::to_string(headerLength) + " bytes (numpy writes a few hundred; at most " +
                     std::to_string(kMaxNpyHeader) + ")");
  std::string headerText(headerLength, '\0');
  if (!in.read(headerText.data(), headerLength)) throw InputError(name + ": truncated header");
  const NpyHeader header = parseNpyHeader(headerText, name);

  NpyArray array;
  array.dtype = header.dtype;
  const std::size_t item = itemSize(array.dtype);
  if (item == 0) throw InputError(name + ": dtype '" + array.dtype + "' is not supported (use uint8 '|u1' or float32 '<f4')");
  if (header.fortranOrder) throw InputError(name + ": only C-order arrays are supported (numpy.ascontiguousarray)");
  // The size the shape claims, without overflow, against the file and the caller's limit before anything is allocated.
  uint64_t bytes = item;
  for (uint64_t d : header.shape) {
    if (d != 0 && bytes > UINT64_MAX / d) throw InputError(name + ": its shape claims more than 2^64 bytes");
    bytes *= d;
    array.shape.push_back(static_cast<std::size_t>(d));
  }
  const uintmax_t dataBytes = fileBytes - std::min<uintmax_t>(fileBytes, 6 + 2 + lengthSize + headerLength);
  if (bytes != dataBytes)
    throw InputError(name + ": its shape needs " + std::to_string(bytes) + " bytes of data but the file has " +
                     std::to_string(dataBytes) + (bytes > dataBytes ? " (truncated data)" : ""));
  if (bytes > maxBytes)
    throw InputError(name + ": " + std::to_string(bytes) + " bytes of data, more than the " + std::to_string(maxBytes) +
                     " it may hold here");
  array.data.resize(static_cast<std::size_t>(bytes));
  if (!in.read(reinterpret_cast<char*>(array.data.data()), static_cast<std::streamsize>(bytes)))
    throw InputError(name + ": truncated data (expected " + std::to_string(bytes) + " bytes)");
  return array;
}

}  // namespace engine
