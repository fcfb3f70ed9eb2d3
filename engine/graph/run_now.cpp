#include "engine/graph/run_now.h"

#include "engine/graph/transient_pool.h"

namespace engine {

void executeGraphNow(GpuContext& context, RenderGraph& graph) {
  TransientPool transients(context);
  context.submitAndWait([&](VkCommandBuffer cmd) { graph.execute({context, cmd, transients, nullptr}); });
}

void runGraphNow(GpuContext& context, const std::function<void(RenderGraph&)>& build) {
  RenderGraph graph;
  build(graph);
  executeGraphNow(context, graph);
}

}  // namespace engine
