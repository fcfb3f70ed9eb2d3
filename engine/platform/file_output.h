#pragma once
// Output files that are whole or absent: a program checks where it will write
// before it does the work, and writes through a temporary file beside the
// target that is renamed over it only once every byte is written, so a full
// disk or an unwritable place is an error that names the file and the
// reason, never a report of success or a partial file.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string_view>

namespace engine {

// Throws InputError unless `file` can be created: its folder exists, is a
// folder and takes files (`what` names the flag or purpose in the message).
void checkOutputPath(const std::filesystem::path& file, std::string_view what);

// Throws InputError when two of the named files (flag, path; empty paths skipped) are the same file, so one
// output would overwrite another, or an output its own input: "--out and --out-raw both name 'x'".
struct NamedFile {
  std::string_view flag;
  std::filesystem::path path;
};
void checkDistinctFiles(std::initializer_list<NamedFile> files);

// Writes `bytes` to `file` (replacing it) through `file`.part; throws
// InputError naming the file and the reason, and leaves no .part behind.
// A device or pipe that exists at `file` (/dev/stdout) is written to, not replaced; a symbolic link is written
// through (the file it names is replaced, the link stays).
void writeFileAtomically(const std::filesystem::path& file, std::span<const std::byte> bytes);
void writeFileAtomically(const std::filesystem::path& file, std::string_view text);

}  // namespace engine
