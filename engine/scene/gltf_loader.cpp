#include "engine/scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "engine/scene/gltf_accessors.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/gltf_lod.h"
#include "engine/scene/gltf_materials.h"
#include "engine/core/input_error.h"

namespace engine {
namespace {

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "unknown";
  }
}

glm::mat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    std::copy(node.matrix.begin(), node.matrix.end(), glm::value_ptr(m));
    return glm::mat4(m);
  }
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return glm::mat4(m);
}

// Triangle list indices for a primitive's vertex order (strips and fans converted).
std::vector<uint32_t> toTriangleList(std::vector<uint32_t> order, int mode) {
  std::vector<uint32_t> list;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    order.resize(order.size() - order.size() % 3);
    return order;
  }
  for (std::size_t i = 2; i < order.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      list.insert(list.end(), {order[0], order[i - 1], order[i]});
    } else if (i % 2 == 0) {
      list.insert(list.end(), {order[i - 2], order[i - 1], order[i]});
    } else {
      list.insert(list.end(), {order[i - 1], order[i - 2], order[i]});  // keep the winding
    }
  }
  return list;
}

class Loader {
 public:
  Loader(const tinygltf::Model& model, const std::string& file) : model_(model), file_(file) {}

  GltfLoadResult run() {
    result_.mesh.textures = loadTextures(model_, [this](const std::string& w) { warn(w); });
    result_.mesh.materials = loadMaterials(model_, result_.mesh.textures.size(), [this](const std::string& w) { warn(w); });
    readLods();
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
      const int scene = model_.defaultScene >= 0 && static_cast<std::size_t>(model_.defaultScene) < model_.scenes.size()
                            ? model_.defaultScene
                            : 0;
      roots = model_.scenes[scene].nodes;
    } else {
      std::vector<bool> isChild(model_.nodes.size(), false);
      for (const tinygltf::Node& node : model_.nodes)
        for (int child : node.children)
          if (child >= 0 && static_cast<std::size_t>(child) < isChild.size()) isChild[child] = true;
      for (std::size_t n = 0; n < model_.nodes.size(); ++n)
        if (!isChild[n]) roots.push_back(static_cast<int>(n));
    }
    visitTrees(roots);
    if (result_.mesh.primitives.empty()) warn("contains no triangles vkclouds can draw");
    computeLodBounds();
    return std::move(result_);
  }

 private:
  void warn(const std::string& message) { result_.warnings.push_back("glTF '" + file_ + "': " + message); }
  [[noreturn]] void fail(const std::string& message) const { throw InputError("glTF '" + file_ + "': " + message); }

  // Walks the node trees from `roots` depth first, each node before its children in their order, with a
  // stack of its own: a chain of 10^5 nodes must not overflow the thread's. glTF's nodes form strict trees, so a
  // node met twice (a cycle, a second parent or a repeated root) is refused, which also bounds the walk by the
  // node count where a shared subtree could otherwise be walked exponentially often.
  void visitTrees(const std::vector<int>& roots) {
    struct Pending {
      int node;
      glm::mat4 parent;
    };
    std::vector<Pending> stack;
    for (auto root = roots.rbegin(); root != roots.rend(); ++root) stack.push_back({*root, glm::mat4(1.0f)});
    std::vector<bool> visited(model_.nodes.size(), false);
    while (!stack.empty()) {
      const Pending next = stack.back();
      stack.pop_back();
      const int nodeIndex = next.node;
      if (nodeIndex < 0 || static_cast<std::size_t>(nodeIndex) >= model_.nodes.size())
        fail("node " + std::to_string(nodeIndex) + " does not exist");
      if (standsIn_[nodeIndex]) continue;  // a coarser level: drawn through its base node, wherever else it appears
      if (visited[nodeIndex])
        fail("node " + std::to_string(nodeIndex) +
             " appears twice in the node hierarchy (a cycle, a second parent or a repeated root; glTF's nodes form trees)");
      visited[nodeIndex] = true;
      const tinygltf::Node& node = model_.nodes[nodeIndex];
      const glm::mat4 world = next.parent * localTransform(node);
      addNodeMeshes(node, next.parent, world, lods_[nodeIndex]);
      for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) stack.push_back({*child, world});
    }
  }

  void addNodeMeshes(const tinygltf::Node& node, const glm::mat4& parent, const glm::mat4& world,
                     const std::optional<NodeLod>& lod) {
    if (!lod) {
      addNodeMesh(node, world, {});
      return;
    }
    const auto group = static_cast<int32_t>(result_.mesh.lodGroups.size());
    result_.mesh.lodGroups.push_back({lod->coverage, lod->viewportHeight});
    addNodeMesh(node, world, {group, 0});
    for (std::size_t k = 0; k < lod->coarser.size(); ++k) {
      const tinygltf::Node& standIn = model_.nodes[lod->coarser[k]];
      addNodeMesh(standIn, parent * localTransform(standIn), {group, static_cast<uint32_t>(k + 1)});
    }
  }

  struct Level {
    int32_t group = -1;
    uint32_t level = 0;
  };

  void addNodeMesh(const tinygltf::Node& node, const glm::mat4& world, Level level) {
    if (node.mesh < 0) return;
    if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) fail("node '" + node.name + "' names a missing mesh");
    const tinygltf::Mesh& mesh = model_.meshes[node.mesh];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) addPrimitive(mesh, p, world, level);
  }

  // MSFT_lod of every node, and which nodes are coarser levels of another.
  void readLods() {
    standsIn_.assign(model_.nodes.size(), false);
    for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
      std::vector<std::string> warnings;
      lods_.push_back(readNodeLod(model_, static_cast<int>(n), warnings));
      for (const std::string& w : warnings) warn(w);
      if (lods_.back())
        for (int id : lods_.back()->coarser) standsIn_[id] = true;
    }
  }

  // A group's bounds hold all its levels.
  void computeLodBounds() {
    std::vector<bool> started(result_.mesh.lodGroups.size(), false);
    for (const Primitive& p : result_.mesh.primitives) {
      if (p.lodGroup < 0) continue;
      LodGroup& group = result_.mesh.lodGroups[p.lodGroup];
      group.boundsMin = started[p.lodGroup] ? glm::min(group.boundsMin, p.boundsMin) : p.boundsMin;
      group.boundsMax = started[p.lodGroup] ? glm::max(group.boundsMax, p.boundsMax) : p.boundsMax;
      started[p.lodGroup] = true;
    }
  }

  void addPrimitive(const tinygltf::Mesh& mesh, std::size_t index, const glm::mat4& world, Level level) {
    const tinygltf::Primitive& primitive = mesh.primitives[index];
    const std::string where = "mesh '" + mesh.name + "' primitive " + std::to_string(index);
    if (primitive.extensions.count("KHR_draco_mesh_compression")) {
      warn(where + " uses KHR_draco_mesh_compression, which vkclouds does not decode; skipped");
      return;
    }
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN) fail(where + " has mode " + std::to_string(mode) + ", which glTF does not define (0 to 6)");
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      warn(where + " has mode " + modeName(mode) + ", which vkclouds does not draw; skipped");
      return;
    }
    const auto attribute = [&](const char* name) {
      auto it = primitive.attributes.find(name);
      return it == primitive.attributes.end() ? -1 : it->second;
    };
    if (attribute("POSITION") < 0) {
      warn(where + " has no POSITION attribute; skipped");
      return;
    }
    MeshData& out = result_.mesh;
    const std::vector<glm::vec4> positions = gltf::readFloats(model_, attribute("POSITION"), 3, 3, "POSITION of " + where);
    const std::size_t count = positions.size();
    for (std::size_t v = 0; v < count; ++v)
      if (!std::isfinite(positions[v].x) || !std::isfinite(positions[v].y) || !std::isfinite(positions[v].z))
        fail("POSITION of " + where + ": vertex " + std::to_string(v) + " is not a finite point");
    auto readOptional = [&](const char* name, int minComponents, int maxComponents) {
      std::vector<glm::vec4> values;
      if (attribute(name) >= 0) {
        values = gltf::readFloats(model_, attribute(name), minComponents, maxComponents, std::string(name) + " of " + where);
        if (values.size() != count)
          fail(std::string(name) + " of " + where + " has " + std::to_string(values.size()) + " elements, POSITION has " +
               std::to_string(count));
      }
      return values;
    };
    const std::vector<glm::vec4> normals = readOptional("NORMAL", 3, 3);
    const std::vector<glm::vec4> uvs = readOptional("TEXCOORD_0", 2, 2);
    const std::vector<glm::vec4> colors = readOptional("COLOR_0", 3, 4);

    const auto base = static_cast<uint32_t>(out.vertices.size());
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
    for (std::size_t v = 0; v < count; ++v) {
      Vertex vertex;
      vertex.position = glm::vec3(world * glm::vec4(glm::vec3(positions[v]), 1.0f));
      if (!normals.empty()) vertex.normal = glm::normalize(normalMatrix * glm::vec3(normals[v]));
      if (!uvs.empty()) vertex.uv = glm::vec2(uvs[v]);
      if (!colors.empty()) vertex.color = colors[v];
      out.vertices.push_back(vertex);
    }

    std::vector<uint32_t> order;
    if (primitive.indices >= 0) {
      order = gltf::readIndices(model_, primitive.indices, "indices of " + where);
      for (uint32_t i : order)
        if (i >= count)
          fail("indices of " + where + " reference vertex " + std::to_string(i) + " of " + std::to_string(count));
    } else {
      order.resize(count);
      for (uint32_t i = 0; i < count; ++i) order[i] = i;
    }
    std::vector<uint32_t> triangles = toTriangleList(std::move(order), mode);
    // A mirroring transform flips the winding; keep front faces counter-clockwise.
    if (glm::determinant(glm::mat3(world)) < 0.0f)
      for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) std::swap(triangles[t + 1], triangles[t + 2]);

    Primitive drawn;
    drawn.lodGroup = level.group;
    drawn.lodLevel = level.level;
    drawn.firstIndex = static_cast<uint32_t>(out.indices.size());
    drawn.indexCount = static_cast<uint32_t>(triangles.size());
    const int material = primitive.material;  // our materials: the default first, then the file's
    if (material >= 0 && static_cast<std::size_t>(material) + 1 >= out.materials.size())
      fail(where + " names material " + std::to_string(material) + " of " + std::to_string(out.materials.size() - 1));
    drawn.material = material >= 0 ? material + 1 : 0;
    for (uint32_t i : triangles) out.indices.push_back(base + i);
    if (drawn.indexCount == 0) {
      warn(where + " has no complete triangle; skipped");
      return;
    }
    drawn.boundsMin = drawn.boundsMax = out.vertices[base].position;
    for (std::size_t v = base; v < out.vertices.size(); ++v) {
      drawn.boundsMin = glm::min(drawn.boundsMin, out.vertices[v].position);
      drawn.boundsMax = glm::max(drawn.boundsMax, out.vertices[v].position);
    }
    out.primitives.push_back(drawn);
    if (normals.empty()) computeNormals(out, drawn.firstIndex, drawn.indexCount);
  }

  const tinygltf::Model& model_;
  std::string file_;
  GltfLoadResult result_;
  std::vector<std::optional<NodeLod>> lods_;  // per node
  std::vector<bool> standsIn_;               // per node: a coarser level of another node
};

}  // namespace

GltfLoadResult loadGltf(const std::filesystem::path& path) {
  const std::string file = path.string();
  tinygltf::Model model;
  std::string warnings;
  readGltfModel(path, model, warnings);
  GltfLoadResult result;
  const std::string prefix = "glTF '" + file + "': ";
  try {
    result = Loader(model, file).run();
  } catch (const InputError& error) {
    // Accessor errors name the accessor but not the file.
    if (std::string_view(error.what()).starts_with(prefix)) throw;
    throw InputError(prefix + error.what());
  }
  if (!warnings.empty()) result.warnings.insert(result.warnings.begin(), "glTF '" + file + "': " + warnings);
  return result;
}

}  // namespace engine
