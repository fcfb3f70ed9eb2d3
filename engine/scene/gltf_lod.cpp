#include "engine/scene/gltf_lod.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>

#include "engine/core/input_error.h"
#include "engine/scene/level_of_detail.h"

namespace engine {

std::optional<NodeLod> readNodeLod(const tinygltf::Model& model, int index, std::vector<std::string>& warnings) {
  const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
  const auto extension = node.extensions.find("MSFT_lod");
  if (extension == node.extensions.end()) return std::nullopt;
  const std::string where = "node '" + node.name + "' MSFT_lod: ";
  const tinygltf::Value& ids = extension->second.Get("ids");
  if (!ids.IsArray()) throw InputError(where + "'ids' must be an array of node indices");
  NodeLod lod;
  for (std::size_t k = 0; k < ids.ArrayLen(); ++k) {
    const tinygltf::Value& id = ids.Get(static_cast<int>(k));
    const std::string entry = "ids[" + std::to_string(k) + "]";
    if (!id.IsInt() || id.Get<int>() < 0 || static_cast<std::size_t>(id.Get<int>()) >= model.nodes.size())
      throw InputError(where + entry + " = " + (id.IsInt() ? std::to_string(id.Get<int>()) : std::string("a non-integer")) +
                       " names no node (the file has " + std::to_string(model.nodes.size()) + ")");
    const int coarser = id.Get<int>();
    if (coarser == index || std::find(lod.coarser.begin(), lod.coarser.end(), coarser) != lod.coarser.end())
      throw InputError(where + entry + " = " + std::to_string(coarser) + " names the node itself or a level already listed");
    lod.coarser.push_back(coarser);
  }
  const std::size_t levels = lod.coarser.size() + 1;
  static const tinygltf::Value kNone;
  // extras may be any JSON value; tinygltf's Get is only for objects.
  auto extra = [&](const char* key) -> const tinygltf::Value& { return node.extras.IsObject() ? node.extras.Get(key) : kNone; };
  const tinygltf::Value& coverage = extra("MSFT_screencoverage");
  bool valid = coverage.IsArray() && coverage.ArrayLen() == levels;
  for (std::size_t k = 0; valid && k < levels; ++k) {
    const tinygltf::Value& c = coverage.Get(static_cast<int>(k));
    valid = c.IsNumber() && c.GetNumberAsDouble() >= 0.0 && (k == 0 || c.GetNumberAsDouble() <= lod.coverage.back());
    if (valid) lod.coverage.push_back(static_cast<float>(c.GetNumberAsDouble()));
  }
  if (!valid) {
    warnings.push_back(where + "needs extras.MSFT_screencoverage with " + std::to_string(levels) +
                       " non-increasing numbers >= 0; drawing its first level only");
    lod.coverage.assign(levels, kNeverCovered);
    lod.coverage[0] = 0.0f;
  }
  const tinygltf::Value& height = extra("lod_viewport_height");
  if (height.IsNumber() && height.GetNumberAsDouble() > 0.0 && std::isfinite(height.GetNumberAsDouble()))
    lod.viewportHeight = static_cast<float>(height.GetNumberAsDouble());
  else if (height.Type() != static_cast<char>(tinygltf::NULL_TYPE))
    warnings.push_back(where + "extras.lod_viewport_height must be a positive number of pixels; ignoring it");
  return lod;
}

}  // namespace engine
