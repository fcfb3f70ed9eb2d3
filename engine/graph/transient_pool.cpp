#include "engine/graph/transient_pool.h"

namespace engine {
namespace {

template <typename Entries>
void retire(Entries& entries, uint64_t frame, uint32_t afterFrames) {
  entries.remove_if([&](const auto& entry) { return entry.lastFrame + afterFrames < frame; });
}

template <typename Entries, typename Desc, typename Create>
const auto& acquire(Entries& entries, const Desc& desc, uint64_t frame, Create&& create) {
  for (auto& entry : entries) {
    if (entry.lastFrame != frame && entry.resource.desc() == desc) {
      entry.lastFrame = frame;
      return entry.resource;
    }
  }
  entries.push_back({create(), frame});
  return entries.back().resource;
}

}  // namespace

void TransientPool::beginFrame() {
  ++frame_;
  retire(images_, frame_, kRetireAfterFrames);
  retire(buffers_, frame_, kRetireAfterFrames);
}

const Image& TransientPool::acquireImage(const ImageDesc& desc, const std::string& name) {
  return acquire(images_, desc, frame_, [&] { return Image(context_, desc, "transient " + name); });
}

const Buffer& TransientPool::acquireBuffer(const BufferDesc& desc, const std::string& name) {
  return acquire(buffers_, desc, frame_, [&] { return Buffer(context_, desc, "transient " + name); });
}

}  // namespace engine
