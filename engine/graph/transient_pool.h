#pragma once
// Physical images and buffers behind the graph's transient resources, kept
// across frames so a steady frame allocates nothing. An entry unused for
// kRetireAfterFrames frames is freed (safe with fewer frames in flight).
#include <cstdint>
#include <list>
#include <string>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"

namespace engine {

class GpuContext;

class TransientPool {
 public:
  static constexpr uint32_t kRetireAfterFrames = 3;

  explicit TransientPool(GpuContext& context) : context_(context) {}

  // Starts a frame: every entry becomes available again; old ones retire.
  void beginFrame();
  // An image/buffer with exactly this description, not yet handed out this frame.
  const Image& acquireImage(const ImageDesc& desc, const std::string& name);
  const Buffer& acquireBuffer(const BufferDesc& desc, const std::string& name);

  std::size_t imageCount() const { return images_.size(); }
  std::size_t bufferCount() const { return buffers_.size(); }

 private:
  template <typename Resource>
  struct Entry {
    Resource resource;
    uint64_t lastFrame = 0;
  };
  GpuContext& context_;
  uint64_t frame_ = 0;
  std::list<Entry<Image>> images_;
  std::list<Entry<Buffer>> buffers_;
};

}  // namespace engine
