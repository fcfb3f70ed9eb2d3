#pragma once
// Copies an image's first mip and layer into a host-visible buffer, leaving the
// buffer ready for the host once the frame's submission has completed (the graph
// ends it in HostRead). Used by the headless target, screenshots and tests.
#include <string>

#include "engine/gpu/buffer.h"
#include "engine/graph/render_graph.h"

namespace engine {

// `buffer` must hold levelZeroBytes() of the image (else std::logic_error);
// `state` tracks it across frames.
void addReadbackPass(RenderGraph& graph, const std::string& name, ImageHandle image, Buffer& buffer, ResourceState& state);

}  // namespace engine
