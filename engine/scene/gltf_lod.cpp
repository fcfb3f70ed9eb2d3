#include "engine/scene/gltf_lod.h"

#include <tiny_gltf.h>

#include "engine/scene/input_error.h"

namespace engine {

std::optional<NodeLod> readNodeLod(const tinygltf::Model& model, const tinygltf::Node& node, std::vector<std::string>& warnings) {
  const auto extension = node.extensions.find("MSFT_lod");
  if (extension == node.extensions.end()) return std::nullopt;
  const std::string where = "node '" + node.name + "' MSFT_lod: ";
  const tinygltf::Value& ids = extension->second.Get("ids");
  if (!ids.IsArray()) throw InputError(where + "'ids' must be an array of node indices");
  NodeLod lod;
  for (std::size_t k = 0; k < ids.ArrayLen(); ++k) {
    const tinygltf::Value& id = ids.Get(static_cast<int>(k));
    if (!id.IsInt() || id.Get<int>() < 0 || static_cast<std::size_t>(id.Get<int>()) >= model.nodes.size())
      throw InputError(where + "id " + std::to_string(k) + " names no node");
    lod.coarser.push_back(id.Get<int>());
  }
  const std::size_t levels = lod.coarser.size() + 1;
  const tinygltf::Value& coverage = node.extras.Get("MSFT_screencoverage");
  bool valid = coverage.IsArray() && coverage.ArrayLen() == levels;
  for (std::size_t k = 0; valid && k < levels; ++k) {
    const tinygltf::Value& c = coverage.Get(static_cast<int>(k));
    valid = c.IsNumber() && c.GetNumberAsDouble() >= 0.0 && (k == 0 || c.GetNumberAsDouble() <= lod.coverage.back());
    if (valid) lod.coverage.push_back(static_cast<float>(c.GetNumberAsDouble()));
  }
  if (!valid) {
    warnings.push_back(where + "needs extras.MSFT_screencoverage with " + std::to_string(levels) +
                       " non-increasing numbers >= 0; drawing its first level only");
    lod.coverage.assign(levels, 2.0f);  // coverage never exceeds 1
    lod.coverage[0] = 0.0f;
  }
  return lod;
}

}  // namespace engine
