#pragma once
// The glTF loader tests' fixture: a folder of its own per test, and a check
// that a load fails with an input error naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/input_error.h"
#include "engine/scene/gltf_loader.h"
#include "tests/support/expect_throw.h"

namespace engine {

class GltfLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("vkclouds_gltf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path file(const std::string& name) const { return dir_ / name; }

  // Expects loading to throw InputError whose message contains `fragment`.
  void expectError(const std::filesystem::path& path, const std::string& fragment) {
    const std::string message = testing_support::expectThrowContaining<InputError>([&] { loadGltf(path); }, fragment);
    EXPECT_NE(message.find(path.filename().string()), std::string::npos) << message;
  }

  std::filesystem::path dir_;
};

// A triangle in the xz plane, counter-clockwise seen from above.
inline const std::vector<float> kTriangle = {0, 0, 0, 0, 0, 1, 1, 0, 0};

}  // namespace engine
