#include "engine/platform/file_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <string>

#include "engine/core/input_error.h"

namespace engine {

void checkOutputPath(const std::filesystem::path& file, std::string_view what) {
  const std::filesystem::path folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  const std::string where = std::string(what) + " '" + file.string() + "'";
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(folder, error);
  if (!std::filesystem::exists(status)) throw InputError(where + ": the folder '" + folder.string() + "' does not exist");
  if (!std::filesystem::is_directory(status)) throw InputError(where + ": '" + folder.string() + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(where + ": cannot write in '" + folder.string() + "' (" + std::strerror(errno) + ")");
  if (std::filesystem::is_directory(std::filesystem::status(file, error)))
    throw InputError(where + ": is a folder, not a file");
}

void checkDistinctFiles(std::initializer_list<NamedFile> files) {
  auto identity = [](const std::filesystem::path& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);  // follows links
    return error ? std::filesystem::absolute(path, error).lexically_normal() : canonical;
  };
  for (auto a = files.begin(); a != files.end(); ++a)
    for (auto b = std::next(a); b != files.end(); ++b)
      if (!a->path.empty() && !b->path.empty() && identity(a->path) == identity(b->path))
        throw InputError(std::string(a->flag) + " and " + std::string(b->flag) + " both name '" + b->path.string() +
                         "': one would overwrite the other");
}

namespace {

[[noreturn]] void failWriting(const std::filesystem::path& file, const char* doing, int code) {
  throw InputError("cannot write '" + file.string() + "': " + doing + " failed (" + std::strerror(code) + ")");
}

// Writes every byte to `out` and closes it (with `sync`, on the disk first): 0, or the errno of what failed.
int writeAndClose(std::FILE* out, std::span<const std::byte> bytes, bool sync) {
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size() && std::fflush(out) == 0 &&
                       (!sync || ::fsync(::fileno(out)) == 0);
  const int writeError = errno;
  if (std::fclose(out) != 0) return written ? errno : writeError;
  return written ? 0 : writeError;
}

// A device or a pipe (/dev/stdout, /dev/full) is written to as it is: renaming a file over it would replace the
// device node (as root, /dev/full became a PNG).
void writeToSpecialFile(const std::filesystem::path& file, std::span<const std::byte> bytes) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (out == nullptr) failWriting(file, "opening it", errno);
  if (const int error = writeAndClose(out, bytes, false); error != 0) failWriting(file, "writing it", error);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& output, std::span<const std::byte> bytes) {
  std::error_code ignored;
  // A symbolic link is written through (the rename would replace the link itself): the file it names, resolved
  // through any chain of links, is the one replaced. A dangling link's target is created.
  std::filesystem::path file = output;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(output, ignored))) {
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(output, ignored);
    if (!ignored) file = resolved;
  }
  const std::filesystem::file_status status = std::filesystem::status(file, ignored);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) && !std::filesystem::is_directory(status))
    return writeToSpecialFile(file, bytes);
  const std::filesystem::path part = file.string() + ".part";
  auto fail = [&](const char* doing, int code) {
    std::remove(part.c_str());
    failWriting(file, doing, code);
  };
  std::FILE* out = std::fopen(part.c_str(), "wb");
  if (out == nullptr) fail("creating it", errno);
  if (const int error = writeAndClose(out, bytes, true); error != 0) fail("writing it", error);
  if (std::rename(part.c_str(), file.c_str()) != 0) fail("renaming it into place", errno);
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view text) {
  writeFileAtomically(file, std::as_bytes(std::span(text.data(), text.size())));
}

}  // namespace engine
