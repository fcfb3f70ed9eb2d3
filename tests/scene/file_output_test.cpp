// Output files are whole or absent: written through a .part file renamed into place, errors name the file and
// the reason and leave nothing behind; output paths are checked before any work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "engine/core/input_error.h"
#include "engine/platform/file_output.h"
#include "tests/support/expect_throw.h"

namespace engine {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(FileOutput, ReplacesAFileWholeAndLeavesNoPartFile) {
  const fs::path file = fs::temp_directory_path() / "vkclouds_output_test.txt";
  writeFileAtomically(file, std::string("first"));
  writeFileAtomically(file, std::string("second, longer"));
  EXPECT_EQ(contents(file), "second, longer");
  EXPECT_FALSE(fs::exists(file.string() + ".part"));
}

TEST(FileOutput, AFailedWriteNamesTheFileAndTheReasonAndLeavesNothing) {
  const fs::path folder = fs::temp_directory_path() / "vkclouds_output_test_folder";
  fs::create_directories(folder);
  testing_support::expectThrowContaining<InputError>([&] { writeFileAtomically(folder, std::string("x")); },
                                                     "cannot write '" + folder.string() + "': renaming it into place failed");
  EXPECT_FALSE(fs::exists(folder.string() + ".part"));
  EXPECT_TRUE(fs::is_directory(folder)) << "the folder in the way is untouched";
  testing_support::expectThrowContaining<InputError>(
      [&] { writeFileAtomically("/nonexistent-vkclouds/out.png", std::string("x")); }, "creating it failed (No such file");
}

// An output that is a symbolic link (a chain of two here) is written through: the file it names changes, the
// links stay links.
TEST(FileOutput, ALinkIsWrittenThroughAndStaysALink) {
  const fs::path folder = fs::temp_directory_path() / "vkclouds_output_test_links";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path target = folder / "target.txt", link = folder / "link.txt", chain = folder / "chain.txt";
  writeFileAtomically(target, std::string("old"));
  fs::create_symlink(target, link);
  fs::create_symlink(link, chain);
  writeFileAtomically(chain, std::string("new through the links"));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(chain)));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(contents(target), "new through the links");
  EXPECT_FALSE(fs::exists(chain.string() + ".part"));
  EXPECT_FALSE(fs::exists(target.string() + ".part"));
  fs::remove_all(folder);
}

TEST(FileOutput, ADeviceIsWrittenToAndNeverReplaced) {
  EXPECT_NO_THROW(writeFileAtomically("/dev/null", std::string("to nowhere")));
  testing_support::expectThrowContaining<InputError>([] { writeFileAtomically("/dev/full", std::string("x")); },
                                                     "cannot write '/dev/full': writing it failed (No space left on device)");
  for (const char* device : {"/dev/null", "/dev/full"}) {
    EXPECT_TRUE(fs::is_character_file(device)) << device << " is still the device";
    EXPECT_FALSE(fs::exists(std::string(device) + ".part"));
  }
}

TEST(FileOutput, OutputPathsAreCheckedBeforeTheWork) {
  EXPECT_NO_THROW(checkOutputPath(fs::temp_directory_path() / "new.png", "--out"));
  EXPECT_NO_THROW(checkOutputPath("relative.png", "--out")) << "the current folder";
  testing_support::expectThrowContaining<InputError>([] { checkOutputPath("/nonexistent-vkclouds/out.png", "--out"); },
                                                     "--out '/nonexistent-vkclouds/out.png': the folder '/nonexistent-vkclouds' does not exist");
  const fs::path file = fs::temp_directory_path() / "vkclouds_output_test.txt";
  writeFileAtomically(file, std::string("a file, not a folder"));
  testing_support::expectThrowContaining<InputError>([&] { checkOutputPath(file / "out.png", "--dump"); }, "is not a folder");
  testing_support::expectThrowContaining<InputError>([] { checkOutputPath(fs::temp_directory_path(), "--json"); },
                                                     "is a folder, not a file");
}

}  // namespace
}  // namespace engine
