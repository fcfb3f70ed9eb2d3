#pragma once
// Input files a program reads whole: regular files only, checked before they
// are opened, so a FIFO never blocks the reader, a directory or a device is
// an input error rather than a bad_alloc or an endless read, and a path the
// system cannot even examine (too long, a symlink loop, a folder it may not
// enter) is an error naming the path and the reason, never an uncaught
// filesystem_error.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace engine {

// Throws InputError ("<what> '<file>': ...") unless `file` is an existing regular file; returns its size.
std::uintmax_t requireRegularFile(const std::filesystem::path& file, std::string_view what);

// The bytes of the regular file `file`, refusing more than `maxBytes` before reading any.
std::vector<unsigned char> readRegularFile(const std::filesystem::path& file, std::string_view what, std::uintmax_t maxBytes);

// As readRegularFile, as text, refusing a NUL byte (text after it would be silently ignored by parsers).
std::string readTextFile(const std::filesystem::path& file, std::string_view what, std::uintmax_t maxBytes);

}  // namespace engine
