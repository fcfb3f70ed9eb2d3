// glTF documents shaped to exhaust the loader: deep nesting, long node chains,
// subtrees shared by several parents. Each loads or is refused in a bounded
// time and stack.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "engine/scene/gltf_file.h"
#include "engine/scene/json_object.h"
#include "tests/scene/gltf_builder.h"
#include "tests/scene/gltf_loader_fixture.h"

namespace engine {
namespace {

using testing::GltfBuilder;

// A .gltf text whose `extras` nest `depth` arrays deep (written as text: building it as a JSON value would
// recurse as deeply as the loader must not).
std::string deepExtras(int depth) {
  return R"({"asset": {"version": "2.0"}, "extras": )" + std::string(depth, '[') + std::string(depth, ']') + "}";
}

void writeGlb(const std::filesystem::path& file, std::string json) {
  while (json.size() % 4) json += ' ';
  auto word = [](std::string& out, uint32_t value) {
    char bytes[4];
    std::memcpy(bytes, &value, 4);
    out.append(bytes, 4);
  };
  std::string glb = "glTF";
  word(glb, 2);
  word(glb, static_cast<uint32_t>(12 + 8 + json.size()));
  word(glb, static_cast<uint32_t>(json.size()));
  glb += "JSON" + json;
  std::ofstream(file, std::ios::binary) << glb;
}

TEST(JsonNestingDepth, CountsArraysAndObjectsButNotBracketsInStrings) {
  EXPECT_EQ(jsonNestingDepth("1", 64), 0);
  EXPECT_EQ(jsonNestingDepth(R"({"a": [1, {"b": []}]})", 64), 4);
  EXPECT_EQ(jsonNestingDepth(R"({"a": "[[[[{{{{", "b": "\"[[["})", 64), 1);
  EXPECT_EQ(jsonNestingDepth(std::string(100000, '['), 5), 6) << "stops one past the limit";
}

TEST_F(GltfLoaderTest, ExtrasNestedTooDeepAreRefusedBeforeTinygltfReadsThem) {
  std::ofstream(file("deep.gltf")) << deepExtras(100000);
  expectError(file("deep.gltf"), "JSON nested deeper than 64 levels");
  writeGlb(file("deep.glb"), deepExtras(100000));
  expectError(file("deep.glb"), "JSON nested deeper than 64 levels");
}

TEST_F(GltfLoaderTest, NestingUpToTheLimitLoads) {
  std::ofstream(file("nested.gltf")) << deepExtras(kMaxJsonDepth);  // the outer object makes it one more
  const GltfLoadResult result = loadGltf(file("nested.gltf"));
  EXPECT_TRUE(result.mesh.primitives.empty());
  std::ofstream(file("too_deep.gltf")) << deepExtras(kMaxJsonDepth + 1);
  expectError(file("too_deep.gltf"), "nested deeper than 64 levels");
}

TEST_F(GltfLoaderTest, AChainOfAHundredThousandNodesLoadsWithTheTransformsOfAllOfThem) {
  GltfBuilder gltf;
  const int mesh = gltf.mesh("tri", {gltf.primitive({{"POSITION", gltf.floats(kTriangle, "VEC3", 3)}})});
  constexpr int kChain = 100000;
  for (int n = 0; n < kChain - 1; ++n) gltf.node({{"children", {n + 1}}, {"translation", {0.0, 1.0, 0.0}}});
  gltf.node({{"mesh", mesh}});
  gltf.scene({0});
  gltf.write(file("chain.gltf"));
  const GltfLoadResult result = loadGltf(file("chain.gltf"));
  ASSERT_EQ(result.mesh.primitives.size(), 1u);
  ASSERT_EQ(result.mesh.vertices.size(), 3u);
  EXPECT_FLOAT_EQ(result.mesh.vertices[0].position.y, kChain - 1.0f);
  EXPECT_FLOAT_EQ(result.mesh.primitives[0].boundsMin.y, kChain - 1.0f);
}

TEST_F(GltfLoaderTest, ASubtreeUnderTwoParentsIsRefusedNotWalkedOverAndOver) {
  // Each node has the next one twice as its children: walked as a tree, 2^40 visits.
  GltfBuilder gltf;
  const int mesh = gltf.mesh("tri", {gltf.primitive({{"POSITION", gltf.floats(kTriangle, "VEC3", 3)}})});
  for (int n = 0; n < 40; ++n) gltf.node({{"children", {n + 1, n + 1}}});
  gltf.node({{"mesh", mesh}});
  gltf.scene({0});
  gltf.write(file("shared.gltf"));
  expectError(file("shared.gltf"), "appears twice in the node hierarchy");
}

TEST_F(GltfLoaderTest, ARootListedTwiceIsRefused) {
  GltfBuilder gltf;
  const int mesh = gltf.mesh("tri", {gltf.primitive({{"POSITION", gltf.floats(kTriangle, "VEC3", 3)}})});
  const int root = gltf.node({{"mesh", mesh}});
  gltf.scene({root, root});
  gltf.write(file("twice.gltf"));
  expectError(file("twice.gltf"), "node 0 appears twice");
}

}  // namespace
}  // namespace engine
