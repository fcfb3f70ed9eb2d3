// Input files are regular files read whole: a FIFO is refused before it is opened (an open would block), a
// folder or a file larger than the reader takes is refused before any byte is read, a path the system cannot
// examine names the reason, and text with a NUL byte is refused where parsers would stop reading.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "engine/core/input_error.h"
#include "engine/platform/file_input.h"
#include "engine/platform/file_output.h"
#include "tests/support/expect_throw.h"

namespace engine {
namespace {

namespace fs = std::filesystem;

TEST(FileInput, ReadsARegularFileWhole) {
  const fs::path file = fs::temp_directory_path() / "vkclouds_input_test.txt";
  writeFileAtomically(file, std::string("seven b"));
  EXPECT_EQ(readTextFile(file, "test", 100), "seven b");
  EXPECT_EQ(readRegularFile(file, "test", 7).size(), 7u);
  testing_support::expectThrowContaining<InputError>([&] { readRegularFile(file, "test", 6); }, "7 bytes, more than the 6 read");
}

TEST(FileInput, RefusesWhatIsNotARegularFileBeforeOpeningIt) {
  const fs::path fifo = fs::temp_directory_path() / "vkclouds_input_test.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  testing_support::expectThrowContaining<InputError>([&] { readRegularFile(fifo, "test", 100); }, "is not a regular file");  // returns, not blocks
  fs::remove(fifo);
  testing_support::expectThrowContaining<InputError>([&] { readRegularFile(fs::temp_directory_path(), "test", 100); }, "is a folder, not a file");
  testing_support::expectThrowContaining<InputError>([&] { readRegularFile("/nonexistent-vkclouds/x", "test", 100); }, "no such file");
  testing_support::expectThrowContaining<InputError>([&] { readRegularFile(fs::temp_directory_path() / std::string(300, 'a'), "test", 100); },
                               "cannot be examined");
}

TEST(FileInput, RefusesTextWithANulByte) {
  const fs::path file = fs::temp_directory_path() / "vkclouds_input_nul.txt";
  writeFileAtomically(file, std::string("{}\0{}", 5));
  testing_support::expectThrowContaining<InputError>([&] { readTextFile(file, "test", 100); }, "a NUL byte at offset 2");
}

}  // namespace
}  // namespace engine
