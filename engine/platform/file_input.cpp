#include "engine/platform/file_input.h"

#include <cstring>
#include <fstream>

#include "engine/core/input_error.h"

namespace engine {
namespace {

std::string named(std::string_view what, const std::filesystem::path& file) {
  return std::string(what) + " '" + file.string() + "'";
}

}  // namespace

std::uintmax_t requireRegularFile(const std::filesystem::path& file, std::string_view what) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (status.type() == std::filesystem::file_type::not_found) throw InputError(named(what, file) + ": no such file");
  if (error) throw InputError(named(what, file) + ": cannot be examined (" + error.message() + ")");
  if (std::filesystem::is_directory(status)) throw InputError(named(what, file) + ": is a folder, not a file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(named(what, file) + ": is not a regular file (a FIFO, socket or device is not read)");
  const std::uintmax_t bytes = std::filesystem::file_size(file, error);
  if (error) throw InputError(named(what, file) + ": cannot tell its size (" + error.message() + ")");
  return bytes;
}

std::vector<unsigned char> readRegularFile(const std::filesystem::path& file, std::string_view what, std::uintmax_t maxBytes) {
  const std::uintmax_t bytes = requireRegularFile(file, what);
  if (bytes > maxBytes)
    throw InputError(named(what, file) + ": " + std::to_string(bytes) + " bytes, more than the " + std::to_string(maxBytes) +
                     " read");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(named(what, file) + ": cannot be opened (" + std::strerror(errno) + ")");
  std::vector<unsigned char> content(static_cast<std::size_t>(bytes));
  if (bytes > 0 && !in.read(reinterpret_cast<char*>(content.data()), static_cast<std::streamsize>(bytes)))
    throw InputError(named(what, file) + ": could not be read whole");
  return content;
}

std::string readTextFile(const std::filesystem::path& file, std::string_view what, std::uintmax_t maxBytes) {
  const std::vector<unsigned char> bytes = readRegularFile(file, what, maxBytes);
  const void* nul = std::memchr(bytes.data(), 0, bytes.size());
  if (nul != nullptr)
    throw InputError(named(what, file) + ": a NUL byte at offset " +
                     std::to_string(static_cast<const unsigned char*>(nul) - bytes.data()) + " (not a text file)");
  return {bytes.begin(), bytes.end()};
}

}  // namespace engine
