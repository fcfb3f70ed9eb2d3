#include "engine/scene/npy.h"

#include <cstring>
#include <fstream>
#include <regex>

#include "engine/core/input_error.h"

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
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError("cannot write '" + file.string() + "'");
  const uint16_t length = static_cast<uint16_t>(header.size());
  out.write(kMagic, 6);
  out.put(1).put(0);
  out.put(static_cast<char>(length & 0xff)).put(static_cast<char>(length >> 8));
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(array.data.data()), static_cast<std::streamsize>(array.data.size()));
  if (!out) throw InputError("cannot write '" + file.string() + "' (disk full?)");
}

NpyArray readNpy(const std::filesystem::path& file) {
  const std::string name = "'" + file.string() + "'";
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
  if (headerLength > 65536) throw InputError(name + ": implausible header length");
  std::string header(headerLength, '\0');
  if (!in.read(header.data(), headerLength)) throw InputError(name + ": truncated header");

  std::smatch match;
  NpyArray array;
  if (!std::regex_search(header, match, std::regex("'descr':\\s*'([^']*)'"))) throw InputError(name + ": header has no descr");
  array.dtype = match[1];
  if (itemSize(array.dtype) == 0)
    throw InputError(name + ": dtype '" + array.dtype + "' is not supported (use uint8 '|u1' or float32 '<f4')");
  if (!std::regex_search(header, match, std::regex("'fortran_order':\\s*(True|False)")) || match[1] == "True")
    throw InputError(name + ": only C-order arrays are supported (numpy.ascontiguousarray)");
  if (!std::regex_search(header, match, std::regex("'shape':\\s*\\(([^)]*)\\)"))) throw InputError(name + ": header has no shape");
  const std::string dims = match[1];
  const std::regex number("\\d+");
  for (std::sregex_iterator it(dims.begin(), dims.end(), number), end; it != end; ++it)
    array.shape.push_back(std::stoull(it->str()));
  const std::size_t bytes = array.elements() * itemSize(array.dtype);
  array.data.resize(bytes);
  if (!in.read(reinterpret_cast<char*>(array.data.data()), static_cast<std::streamsize>(bytes)))
    throw InputError(name + ": truncated data (expected " + std::to_string(bytes) + " bytes)");
  return array;
}

}  // namespace engine
