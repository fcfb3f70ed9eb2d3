#pragma once
// Builds a render graph, records it into one command buffer, submits and waits.
#include <functional>

#include "engine/gpu/context.h"
#include "engine/graph/render_graph.h"
#include "engine/graph/transient_pool.h"

namespace engine::testing {

inline void executeGraph(GpuContext& context, RenderGraph& graph) {
  TransientPool transients(context);
  context.submitAndWait([&](VkCommandBuffer cmd) { graph.execute({context, cmd, transients, nullptr}); });
}

inline void runGraph(GpuContext& context, const std::function<void(RenderGraph&)>& build) {
  RenderGraph graph;
  build(graph);
  executeGraph(context, graph);
}

}  // namespace engine::testing
