#pragma once
// Helpers for render-graph tests that run without a GPU: fake handles and
// small pass shapes.
#include <string>
#include <vector>

#include "engine/graph/render_graph.h"

namespace engine::testing {

inline ImageDesc colorDesc(uint32_t size = 64) {
  return ImageDesc::image2D(size, size, VK_FORMAT_R16G16B16A16_SFLOAT);
}

// An imported image whose Vulkan handles are never touched by compile().
struct FakeImport {
  ResourceState state;
  ImportedImage image(VkImageUsageFlags usage = ~0u) {
    ImportedImage imported;
    imported.desc = colorDesc();
    imported.desc.usage = usage;
    imported.state = &state;
    return imported;
  }
  ImportedBuffer buffer(VkBufferUsageFlags usage = ~0u) {
    ImportedBuffer imported;
    imported.desc = {1024, usage, MemoryUsage::DeviceLocal};
    imported.state = &state;
    return imported;
  }
};

inline std::vector<std::string> keptPassNames(RenderGraph& graph) {
  std::vector<std::string> names;
  for (const CompiledPass& pass : graph.compile().passes) names.emplace_back(graph.passName(pass.pass));
  return names;
}

inline std::vector<std::string> culledPassNames(RenderGraph& graph) {
  std::vector<std::string> names;
  for (uint32_t pass : graph.compile().culled) names.emplace_back(graph.passName(pass));
  return names;
}

// The barriers recorded before the kept pass called `name`.
inline const std::vector<GraphBarrier>& barriersBefore(RenderGraph& graph, const std::string& name) {
  for (const CompiledPass& pass : graph.compile().passes)
    if (graph.passName(pass.pass) == name) return pass.barriers;
  throw std::runtime_error("no kept pass named " + name);
}

}  // namespace engine::testing
