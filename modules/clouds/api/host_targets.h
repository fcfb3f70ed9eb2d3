#pragma once
// The host's colour and depth images in the module's frame graph: checked
// against what the passes need (formats, usage, sizes, layouts), imported with
// the state the host says they are in, and handed back in the state it asks for.
#include "engine/gpu/context.h"
#include "engine/graph/render_graph.h"
#include "vkclouds/frame.h"

namespace clouds::api {

// Throws InputError / UsageError naming the target and the problem.
void checkTargets(const engine::GpuContext& gpu, const vkclouds::Targets& targets);

struct ImportedTargets {
  engine::ImageHandle color, depth;
};

// `colorState` and `depthState` live as long as the graph (one frame).
ImportedTargets importTargets(engine::RenderGraph& graph, const vkclouds::Targets& targets,
                              engine::ResourceState& colorState, engine::ResourceState& depthState);

}  // namespace clouds::api
