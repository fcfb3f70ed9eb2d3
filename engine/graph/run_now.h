#pragma once
// Runs a render graph outside a frame loop: records it into one command
// buffer, submits it and waits (loading, tools, tests). Transients live in a
// pool of their own for that one submission.
#include <functional>

#include "engine/gpu/context.h"
#include "engine/graph/render_graph.h"

namespace engine {

void executeGraphNow(GpuContext& context, RenderGraph& graph);
void runGraphNow(GpuContext& context, const std::function<void(RenderGraph&)>& build);

}  // namespace engine
