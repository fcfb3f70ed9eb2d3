// glTF loading: real files, hierarchy, attributes, and every kind of bad file.
#include <gtest/gtest.h>

#include <stb/stb_image_write.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include "engine/scene/gltf_loader.h"
#include "engine/core/input_error.h"
#include "engine/scene/level_of_detail.h"
#include "tests/scene/gltf_builder.h"
#include "tests/scene/gltf_loader_fixture.h"
#include "tests/support/expect_throw.h"

namespace engine {
namespace {

using testing::GltfBuilder;
namespace fs = std::filesystem;

TEST_F(GltfLoaderTest, EmbeddedBufferTriangleGetsComputedNormals) {
  GltfBuilder gltf;
  const int position = gltf.floats(kTriangle, "VEC3", 3);
  gltf.scene({gltf.node({{"mesh", gltf.mesh("tri", {gltf.primitive({{"POSITION", position}})})}})});
  gltf.write(file("tri.gltf"));
  const GltfLoadResult result = loadGltf(file("tri.gltf"));
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(result.mesh.vertices.size(), 3u);
  ASSERT_EQ(result.mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
  for (const Vertex& v : result.mesh.vertices) {
    EXPECT_NEAR(v.normal.y, 1.0f, 1e-6f);
    EXPECT_EQ(v.color, glm::vec4(1.0f));
  }
}

TEST_F(GltfLoaderTest, ExternalBufferIndexedQuadUnderANodeHierarchy) {
  GltfBuilder gltf;
  const int position = gltf.floats({0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1}, "VEC3", 3);
  const int normal = gltf.floats({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}, "VEC3", 3);
  const int uv = gltf.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2", 2);
  const int color = gltf.accessor(gltf.view(std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128}),
                                  GltfBuilder::kUnsignedByte, "VEC4", 4, true);
  const int indices = gltf.accessor(gltf.view(std::vector<uint16_t>{0, 2, 1, 0, 3, 2}), GltfBuilder::kUnsignedShort, "SCALAR", 6);
  gltf.doc()["materials"].push_back({{"name", "tinted"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}}}});
  const int mesh = gltf.mesh("quad", {gltf.primitive({{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}, {"COLOR_0", color}},
                                                     indices, 4, 0)});
  const int child = gltf.node({{"mesh", mesh}, {"scale", {2.0, 2.0, 2.0}}});
  gltf.scene({gltf.node({{"translation", {10.0, 0.0, 0.0}}, {"children", {child}}})});
  gltf.write(file("quad.gltf"), false);
  const GltfLoadResult result = loadGltf(file("quad.gltf"));
  const MeshData& mesh_ = result.mesh;
  ASSERT_EQ(mesh_.vertices.size(), 4u);
  EXPECT_EQ(mesh_.vertices[2].position, glm::vec3(12.0f, 0.0f, 2.0f));  // parent translate after child scale
  EXPECT_EQ(mesh_.vertices[2].uv, glm::vec2(1.0f, 1.0f));
  EXPECT_EQ(mesh_.vertices[1].color, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
  EXPECT_NEAR(mesh_.vertices[3].color.a, 128.0f / 255.0f, 1e-6f);
  EXPECT_EQ(mesh_.indices.size(), 6u);
  ASSERT_EQ(mesh_.primitives.size(), 1u);
  EXPECT_EQ(mesh_.materials[mesh_.primitives[0].material].baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(mesh_.primitives[0].boundsMin, glm::vec3(10.0f, 0.0f, 0.0f));  // in world space
  EXPECT_EQ(mesh_.primitives[0].boundsMax, glm::vec3(12.0f, 0.0f, 2.0f));
}

TEST_F(GltfLoaderTest, StripsAndFansBecomeTriangleLists) {
  GltfBuilder gltf;
  const int position = gltf.floats({0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 2, 0, 0}, "VEC3", 3);
  gltf.scene({gltf.node({{"mesh", gltf.mesh("both", {gltf.primitive({{"POSITION", position}}, -1, 5),
                                                     gltf.primitive({{"POSITION", position}}, -1, 6)})}})});
  gltf.write(file("strips.gltf"));
  const MeshData mesh = loadGltf(file("strips.gltf")).mesh;
  ASSERT_EQ(mesh.primitives.size(), 2u);
  EXPECT_EQ(mesh.primitives[0].indexCount, 9u);  // 5 strip vertices: 3 triangles
  EXPECT_EQ(mesh.primitives[1].indexCount, 9u);
  // Strip triangle 1 is (1, 2, 3) reordered to keep the winding: (2, 1, 3).
  EXPECT_EQ(mesh.indices[3], 2u);
  EXPECT_EQ(mesh.indices[4], 1u);
  EXPECT_EQ(mesh.indices[5], 3u);
}

TEST_F(GltfLoaderTest, UnsupportedPrimitivesAreSkippedWithAWarningNamingThem) {
  GltfBuilder gltf;
  const int position = gltf.floats(kTriangle, "VEC3", 3);
  nlohmann::json draco = gltf.primitive({{"POSITION", position}});
  draco["extensions"] = {{"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}};
  gltf.scene({gltf.node({{"mesh", gltf.mesh("mixed", {gltf.primitive({{"POSITION", position}}, -1, 0),
                                                      gltf.primitive({{"POSITION", position}}, -1, 1), draco,
                                                      gltf.primitive({{"POSITION", position}})})}})});
  gltf.write(file("mixed.gltf"));
  const GltfLoadResult result = loadGltf(file("mixed.gltf"));
  EXPECT_EQ(result.mesh.primitives.size(), 1u);
  std::string warnings;
  for (const std::string& w : result.warnings) warnings += w + "\n";
  EXPECT_NE(warnings.find("mode POINTS"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("mode LINES"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("KHR_draco_mesh_compression"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("mesh 'mixed' primitive 0"), std::string::npos) << warnings;
}

TEST_F(GltfLoaderTest, BaseColorTextureFromAnEmbeddedPng) {
  const std::vector<uint8_t> texels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  std::vector<uint8_t> png;
  stbi_write_png_to_func([](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  }, &png, 2, 2, 4, texels.data(), 8);
  GltfBuilder gltf;
  const int position = gltf.floats(kTriangle, "VEC3", 3);
  gltf.doc()["images"] = {{{"uri", "data:image/png;base64," + testing::base64(png)}}};
  gltf.doc()["textures"] = {{{"source", 0}}};
  gltf.doc()["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  gltf.scene({gltf.node({{"mesh", gltf.mesh("textured", {gltf.primitive({{"POSITION", position}}, -1, 4, 0)})}})});
  gltf.write(file("textured.gltf"));
  const MeshData mesh = loadGltf(file("textured.gltf")).mesh;
  ASSERT_EQ(mesh.textures.size(), 1u);
  EXPECT_EQ(mesh.textures[0].width, 2u);
  EXPECT_EQ(mesh.textures[0].rgba, texels);
  EXPECT_EQ(mesh.materials[mesh.primitives[0].material].baseColorTexture, 0);
}

TEST_F(GltfLoaderTest, TheGeneratedTerrainLoads) {
  const GltfLoadResult result = loadGltf(fs::path(VKCLOUDS_BINARY_DIR) / "bin" / "terrain.glb");
  EXPECT_TRUE(result.warnings.empty());
  // 8 x 8 chunks of 16 x 16 cells, each in three levels of detail (MSFT_lod).
  const MeshData& mesh = result.mesh;
  ASSERT_EQ(mesh.lodGroups.size(), 64u);
  ASSERT_EQ(mesh.primitives.size(), 64u * 3u);
  const uint32_t trianglesPerLevel[3] = {16 * 16 * 2, 216, 104};  // full; then interiors of 2x2 and 4x4 cells
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Primitive& p : mesh.primitives) {
    ASSERT_GE(p.lodGroup, 0);
    ASSERT_LT(p.lodLevel, 3u);
    EXPECT_EQ(p.indexCount, trianglesPerLevel[p.lodLevel] * 3);
    EXPECT_NEAR(p.boundsMax.x - p.boundsMin.x, 512.0f, 1e-3f);
    lo = glm::min(lo, p.boundsMin);
    hi = glm::max(hi, p.boundsMax);
  }
  for (const LodGroup& group : mesh.lodGroups) {
    ASSERT_EQ(group.coverage.size(), 3u);
    EXPECT_GE(group.coverage[0], group.coverage[1]);
    EXPECT_EQ(group.coverage[2], 0.0f);  // the coarsest level at any distance
    EXPECT_NEAR(group.boundsMax.z - group.boundsMin.z, 512.0f, 1e-3f);
  }
  EXPECT_NEAR(hi.x - lo.x, 4096.0f, 1.0f);
  EXPECT_NEAR(hi.z - lo.z, 4096.0f, 1.0f);
  EXPECT_GT(hi.y, 300.0f);
  bool coloured = false;
  for (const Vertex& v : mesh.vertices) {
    ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
    coloured = coloured || v.color != glm::vec4(1.0f);
  }
  EXPECT_TRUE(coloured);
}

// Three triangle meshes, each a level of one object, under a translated parent.
struct LodFile {
  GltfBuilder gltf;
  int base = -1, coarser1 = -1, coarser2 = -1, parent = -1;
  LodFile() {
    const int position = gltf.floats({0, 0, 0, 0, 0, 1, 1, 0, 0}, "VEC3", 3);
    for (int* node : {&base, &coarser1, &coarser2}) *node = gltf.node({{"mesh", gltf.mesh("level", {gltf.primitive({{"POSITION", position}})})}});
    gltf.doc()["nodes"][base]["extensions"] = {{"MSFT_lod", {{"ids", {coarser1, coarser2}}}}};
    parent = gltf.node({{"translation", {0.0, 5.0, 0.0}}, {"children", {base}}});
  }
};

TEST_F(GltfLoaderTest, MsftLodLevelsFormOneGroupDrawnThroughTheirBaseNode) {
  LodFile lod;
  lod.gltf.doc()["nodes"][lod.base]["extras"] = {{"MSFT_screencoverage", {0.5, 0.1, 0.0}}};
  lod.gltf.write(file("lod.gltf"), false);  // no scene: every node that is nobody's child is a root, stand-ins excepted
  const GltfLoadResult result = loadGltf(file("lod.gltf"));
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(result.mesh.lodGroups.size(), 1u);
  EXPECT_EQ(result.mesh.lodGroups[0].coverage, (std::vector<float>{0.5f, 0.1f, 0.0f}));
  ASSERT_EQ(result.mesh.primitives.size(), 3u);  // each level once, not the stand-ins again as roots
  for (uint32_t level = 0; level < 3; ++level) {
    EXPECT_EQ(result.mesh.primitives[level].lodGroup, 0);
    EXPECT_EQ(result.mesh.primitives[level].lodLevel, level);
    EXPECT_EQ(result.mesh.primitives[level].boundsMin.y, 5.0f) << "stand-ins take the base node's parent transform";
  }
  EXPECT_EQ(result.mesh.lodGroups[0].boundsMax, glm::vec3(1.0f, 5.0f, 1.0f));
}

TEST_F(GltfLoaderTest, MsftLodWithoutUsableCoverageDrawsItsFirstLevel) {
  for (const nlohmann::json& coverage : {nlohmann::json(), nlohmann::json{0.5, 0.1}, nlohmann::json{0.1, 0.5, 0.0}}) {
    LodFile lod;
    if (!coverage.is_null()) lod.gltf.doc()["nodes"][lod.base]["extras"] = {{"MSFT_screencoverage", coverage}};
    lod.gltf.write(file("lod_warn.gltf"), false);
    const GltfLoadResult result = loadGltf(file("lod_warn.gltf"));
    ASSERT_EQ(result.warnings.size(), 1u) << coverage;
    EXPECT_NE(result.warnings[0].find("MSFT_screencoverage"), std::string::npos) << result.warnings[0];
    ASSERT_EQ(result.mesh.lodGroups.size(), 1u);
    EXPECT_EQ(selectLevel(result.mesh.lodGroups[0].coverage, 1.0f), 0);
    EXPECT_EQ(selectLevel(result.mesh.lodGroups[0].coverage, 0.0f), 0) << "level 0 at any distance";
  }
}

TEST_F(GltfLoaderTest, MsftLodReadsTheViewportHeightItsThresholdsWereSetFor) {
  LodFile lod;
  lod.gltf.doc()["nodes"][lod.base]["extras"] = {{"MSFT_screencoverage", {0.5, 0.1, 0.0}}, {"lod_viewport_height", 720}};
  lod.gltf.write(file("lod_height.gltf"), false);
  GltfLoadResult result = loadGltf(file("lod_height.gltf"));
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(result.mesh.lodGroups.size(), 1u);
  EXPECT_EQ(result.mesh.lodGroups[0].viewportHeight, 720.0f);

  for (const nlohmann::json& bad : {nlohmann::json(-1), nlohmann::json(0), nlohmann::json("720")}) {
    lod.gltf.doc()["nodes"][lod.base]["extras"]["lod_viewport_height"] = bad;
    lod.gltf.write(file("lod_height_bad.gltf"), false);
    result = loadGltf(file("lod_height_bad.gltf"));
    ASSERT_EQ(result.warnings.size(), 1u) << bad;
    EXPECT_NE(result.warnings[0].find("lod_viewport_height must be a positive number"), std::string::npos) << result.warnings[0];
    EXPECT_EQ(result.mesh.lodGroups[0].viewportHeight, 0.0f) << "ignored: thresholds taken as they are";
    EXPECT_EQ(result.mesh.lodGroups[0].coverage, (std::vector<float>{0.5f, 0.1f, 0.0f}));
  }
}

TEST_F(GltfLoaderTest, MsftLodIdsMustNameNodes) {
  LodFile lod;
  lod.gltf.doc()["nodes"][lod.base]["extensions"]["MSFT_lod"]["ids"] = {lod.coarser1, 99};
  lod.gltf.write(file("lod_bad.gltf"), false);
  expectError(file("lod_bad.gltf"), "MSFT_lod: ids[1] = 99 names no node (the file has 4)");
  lod.gltf.doc()["nodes"][lod.base]["extensions"]["MSFT_lod"]["ids"] = {lod.coarser1, lod.base};
  lod.gltf.write(file("lod_self.gltf"), false);
  expectError(file("lod_self.gltf"), "ids[1] = 0 names the node itself");
}

TEST_F(GltfLoaderTest, AStandInIsDrawnOnlyAsItsLevelEvenWhenItIsAChild) {
  LodFile lod;
  lod.gltf.doc()["nodes"][lod.base]["extras"] = {{"MSFT_screencoverage", {0.5, 0.1, 0.0}}};
  lod.gltf.doc()["nodes"][lod.parent]["children"] = {lod.base, lod.coarser2};  // a coarser level listed as a child too
  lod.gltf.scene({lod.parent});
  lod.gltf.write(file("lod_child.gltf"), false);
  const GltfLoadResult result = loadGltf(file("lod_child.gltf"));
  ASSERT_EQ(result.mesh.primitives.size(), 3u);
  for (const Primitive& p : result.mesh.primitives) EXPECT_EQ(p.lodGroup, 0);
}

TEST_F(GltfLoaderTest, ASceneNamingAMissingNodeFailsClearly) {
  LodFile lod;
  lod.gltf.scene({lod.parent, 42});
  lod.gltf.write(file("missing_node.gltf"), false);
  expectError(file("missing_node.gltf"), "node 42 does not exist");
}

TEST_F(GltfLoaderTest, MissingFile) { expectError(file("nowhere.glb"), "no such file"); }

TEST_F(GltfLoaderTest, InvalidJson) {
  std::ofstream(file("broken.gltf")) << "{ \"asset\": { \"version\": \"2.0\" ";
  expectError(file("broken.gltf"), "parse error");
}

TEST_F(GltfLoaderTest, TruncatedGlb) {
  std::ifstream in(fs::path(VKCLOUDS_BINARY_DIR) / "bin" / "terrain.glb", std::ios::binary);
  std::vector<char> bytes(4096);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::ofstream(file("truncated.glb"), std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  expectError(file("truncated.glb"), "Invalid glTF binary");
}

TEST_F(GltfLoaderTest, AccessorBeyondItsBufferView) {
  GltfBuilder gltf;
  const int position = gltf.accessor(gltf.view(kTriangle), GltfBuilder::kFloat, "VEC3", 300);
  gltf.scene({gltf.node({{"mesh", gltf.mesh("long", {gltf.primitive({{"POSITION", position}})})}})});
  gltf.write(file("overrun.gltf"));
  expectError(file("overrun.gltf"), "POSITION of mesh 'long' primitive 0 (accessor 0): reads 300 elements");
}

// Offsets near 2^64 and counts near 2^62 must not wrap the bounds checks (a crash, or a mesh read from before the buffer).
TEST_F(GltfLoaderTest, OffsetsAndCountsThatWouldWrapAreRefused) {
  for (const char* what : {"view offset", "accessor offset", "count"}) {
    GltfBuilder gltf;
    const int position = gltf.accessor(gltf.view(kTriangle), GltfBuilder::kFloat, "VEC3", 3);
    gltf.scene({gltf.node({{"mesh", gltf.mesh("wrap", {gltf.primitive({{"POSITION", position}})})}})});
    const std::string w = what;
    if (w == "view offset") gltf.doc()["bufferViews"][0]["byteOffset"] = 18446744073709551600ull;
    if (w == "accessor offset") gltf.doc()["accessors"][0]["byteOffset"] = 18446744073709551600ull;
    if (w == "count") gltf.doc()["accessors"][0]["count"] = 4611686018427387904ull;
    gltf.write(file("wrap.gltf"));
    testing_support::expectThrowContaining<InputError>([&] { loadGltf(file("wrap.gltf")); }, "(accessor 0)");
  }
}

// Negative or fractional sizes, which tinygltf would read as 0 or otherwise than written, are refused by name.
TEST_F(GltfLoaderTest, SizesThatAreNotWholeNumbersAreRefused) {
  for (const auto& [array, key, value] : {std::tuple{"bufferViews", "byteOffset", -16.0}, std::tuple{"accessors", "byteOffset", -4.0},
                                          std::tuple{"bufferViews", "byteStride", -12.0}, std::tuple{"accessors", "count", 2.5}}) {
    GltfBuilder gltf;
    const int position = gltf.accessor(gltf.view(kTriangle), GltfBuilder::kFloat, "VEC3", 3);
    gltf.scene({gltf.node({{"mesh", gltf.mesh("sizes", {gltf.primitive({{"POSITION", position}})})}})});
    if (value == static_cast<int>(value)) gltf.doc()[array][0][key] = static_cast<int>(value);
    else gltf.doc()[array][0][key] = value;
    gltf.write(file("sizes.gltf"));
    testing_support::expectThrowContaining<InputError>([&] { loadGltf(file("sizes.gltf")); },
                                                       std::string(array) + "[0]." + key + " is ");
  }
}

TEST_F(GltfLoaderTest, IndexBeyondTheVertices) {
  GltfBuilder gltf;
  const int position = gltf.floats(kTriangle, "VEC3", 3);
  const int indices = gltf.accessor(gltf.view(std::vector<uint32_t>{0, 1, 7}), GltfBuilder::kUnsignedInt, "SCALAR", 3);
  gltf.scene({gltf.node({{"mesh", gltf.mesh("bad", {gltf.primitive({{"POSITION", position}}, indices)})}})});
  gltf.write(file("index.gltf"));
  expectError(file("index.gltf"), "reference vertex 7 of 3");
}

TEST_F(GltfLoaderTest, NodeCycle) {
  GltfBuilder gltf;
  gltf.node({{"children", {1}}});
  gltf.node({{"children", {0}}});
  gltf.scene({0});
  gltf.write(file("cycle.gltf"));
  expectError(file("cycle.gltf"), "cycle");
}

TEST_F(GltfLoaderTest, AttributeCountMismatch) {
  GltfBuilder gltf;
  const int position = gltf.floats(kTriangle, "VEC3", 3);
  const int normal = gltf.floats({0, 1, 0}, "VEC3", 3);
  gltf.scene({gltf.node({{"mesh", gltf.mesh("odd", {gltf.primitive({{"POSITION", position}, {"NORMAL", normal}})})}})});
  gltf.write(file("mismatch.gltf"));
  expectError(file("mismatch.gltf"), "NORMAL of mesh 'odd' primitive 0 has 1 elements, POSITION has 3");
}

}  // namespace
}  // namespace engine
