#pragma once
// Reading glTF's MSFT_lod node extension: a node names coarser nodes that
// stand in for it, and its extras' MSFT_screencoverage says from which share
// of the screen down each level is drawn (engine/scene/level_of_detail.h).
#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace engine {

struct NodeLod {
  std::vector<int> coarser;     // node indices, finer first (level 1, 2, ...)
  std::vector<float> coverage;  // per level, level 0 first
  float viewportHeight = 0.0f;  // extras.lod_viewport_height (pixels) the thresholds were set for; 0: not given
};

// The levels of node `index`, or nothing without MSFT_lod. Ids that name no
// node, the node itself or one node twice throw InputError; missing or
// malformed coverage gives a warning and draws level 0 only (coverage 0 for
// it, kNeverCovered for the rest), and so does a lod_viewport_height that is
// not a positive number (then ignored).
std::optional<NodeLod> readNodeLod(const tinygltf::Model& model, int index, std::vector<std::string>& warnings);

}  // namespace engine
