// glTF content that is well formed JSON but not a drawable glTF 2.0 mesh is refused with the part named, not
// drawn as something else: a vertex that is not a finite point, a material the file does not have (it had been
// drawn with the default one), a primitive mode glTF does not define (it had only warned), a .glb of glTF 1.0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "tests/scene/gltf_builder.h"
#include "tests/scene/gltf_loader_fixture.h"

namespace engine {
namespace {

using testing::GltfBuilder;

TEST_F(GltfLoaderTest, AVertexThatIsNotAFinitePointIsRefused) {
  std::vector<float> triangle = kTriangle;
  triangle[4] = std::numeric_limits<float>::quiet_NaN();
  GltfBuilder gltf;
  gltf.scene({gltf.node({{"mesh", gltf.mesh("nan", {gltf.primitive({{"POSITION", gltf.floats(triangle, "VEC3", 3)}})})}})});
  gltf.write(file("nan.gltf"));
  expectError(file("nan.gltf"), "POSITION of mesh 'nan' primitive 0: vertex 1 is not a finite point");
}

TEST_F(GltfLoaderTest, AMaterialTheFileDoesNotHaveIsRefused) {
  GltfBuilder gltf;
  const int position = gltf.floats(kTriangle, "VEC3", 3);
  gltf.scene({gltf.node({{"mesh", gltf.mesh("m", {gltf.primitive({{"POSITION", position}}, -1, 4, 3)})}})});
  gltf.write(file("material.gltf"));
  expectError(file("material.gltf"), "mesh 'm' primitive 0 names material 3 of 0");
}

TEST_F(GltfLoaderTest, AModeGltfDoesNotDefineIsRefused) {
  GltfBuilder gltf;
  const int position = gltf.floats(kTriangle, "VEC3", 3);
  gltf.scene({gltf.node({{"mesh", gltf.mesh("odd", {gltf.primitive({{"POSITION", position}}, -1, 99)})}})});
  gltf.write(file("mode.gltf"));
  expectError(file("mode.gltf"), "has mode 99, which glTF does not define");
}

TEST_F(GltfLoaderTest, AGlbOfGltf1IsRefused) {
  std::ifstream in(std::filesystem::path(VKCLOUDS_BINARY_DIR) / "bin" / "terrain.glb", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 12u);
  const uint32_t one = 1;
  std::memcpy(bytes.data() + 4, &one, sizeof(one));
  std::ofstream(file("old.glb"), std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  expectError(file("old.glb"), "a .glb of version 1");
}

}  // namespace
}  // namespace engine
