// RenderGraph::toDot(): the graph as Graphviz, for docs and debugging.
#include <algorithm>

#include "engine/graph/render_graph.h"

namespace engine {

std::string RenderGraph::toDot() {
  const CompiledGraph& compiled = compile();
  std::string dot = "digraph render_graph {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n";
  for (uint32_t p = 0; p < passes_.size(); ++p) {
    const bool culled = std::find(compiled.culled.begin(), compiled.culled.end(), p) != compiled.culled.end();
    dot += "  p" + std::to_string(p) + " [shape=box, label=\"" + passes_[p].name + "\"" +
           (culled ? ", style=dashed" : ", style=filled, fillcolor=\"#ffe9b3\"") + "];\n";
  }
  for (uint32_t r = 0; r < resources_.size(); ++r) {
    const ResourceNode& node = resources_[r];
    for (uint32_t v = 0; v <= node.version; ++v)
      dot += "  r" + std::to_string(r) + "v" + std::to_string(v) + " [shape=ellipse, label=\"" + node.name +
             (v ? " v" + std::to_string(v) : std::string()) + "\"" + (node.imported ? ", peripheries=2" : "") + "];\n";
  }
  for (uint32_t p = 0; p < passes_.size(); ++p) {
    for (const Use& use : passes_[p].uses) {
      const std::string resource = "r" + std::to_string(use.resource) + "v";
      const std::string label = std::string(" [label=\"") + accessInfo(use.access).name + "\"]";
      if (use.write) {
        if (use.readsPrevious)
          dot += "  " + resource + std::to_string(use.version - 1) + " -> p" + std::to_string(p) + ";\n";
        dot += "  p" + std::to_string(p) + " -> " + resource + std::to_string(use.version) + label + ";\n";
      } else {
        dot += "  " + resource + std::to_string(use.version) + " -> p" + std::to_string(p) + label + ";\n";
      }
    }
  }
  return dot + "}\n";
}

}  // namespace engine
