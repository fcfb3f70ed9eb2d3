#pragma once
// The render graph: passes declare what they read and write, the graph
// orders them, culls the ones nobody needs, allocates transient resources,
// and records the barriers between them. See docs/render_graph.md.
//
//   auto& data = graph.addPass<Data>("name",
//       [&](PassBuilder& b, Data& d) { d.out = b.write(b.createImage(...), Access::ComputeStorageWrite); },
//       [=](const PassResources& r, const Data& d, VkCommandBuffer cmd) { /* record */ });
//
// Setup runs inside addPass and only declares; execute runs in execute()
// for passes that survive culling.
#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/graph/access.h"
#include "engine/graph/compiled_graph.h"
#include "engine/graph/resources.h"

namespace engine {

class GpuContext;
class GpuTimer;
class PassResources;
class RenderGraph;
class TransientPool;
struct VulkanFunctions;

class PassBuilder {
 public:
  // Transient resources: created by the graph when a kept pass uses them,
  // pooled across frames. Usage flags come from the declared accesses.
  ImageHandle createImage(std::string name, const ImageDesc& desc);
  BufferHandle createBuffer(std::string name, const BufferDesc& desc);

  ImageHandle read(ImageHandle image, Access access);
  BufferHandle read(BufferHandle buffer, Access access);
  // A write (or read-write) creates the resource's next version.
  [[nodiscard]] ImageHandle write(ImageHandle image, Access access);
  [[nodiscard]] BufferHandle write(BufferHandle buffer, Access access);

  // Attachments of a raster pass: the graph begins and ends rendering
  // around execute and sets the viewport and scissor to the attachments.
  [[nodiscard]] ImageHandle colorAttachment(ImageHandle image, LoadOp load, VkClearColorValue clear = {});
  [[nodiscard]] ImageHandle depthAttachment(ImageHandle image, LoadOp load, float clearDepth = 0.0f);
  ImageHandle depthTest(ImageHandle image);  // read-only depth attachment

  // Never culled (the pass has effects outside the graph).
  void sideEffect();

 private:
  friend class RenderGraph;
  PassBuilder(RenderGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}
  RenderGraph& graph_;
  uint32_t pass_;
};

// What execute callbacks see: the Vulkan objects behind their handles.
class PassResources {
 public:
  VkImage image(ImageHandle handle) const;
  VkImageView view(ImageHandle handle) const;
  // The physical image's description: for a transient, the usage is every declared access's.
  const ImageDesc& imageDesc(ImageHandle handle) const;
  VkBuffer buffer(BufferHandle handle) const;
  VkDeviceSize size(BufferHandle handle) const;

 private:
  friend class RenderGraph;
  struct Physical {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkBuffer buffer = VK_NULL_HANDLE;
    ImageDesc imageDesc;
    BufferDesc bufferDesc;
  };
  const Physical& at(uint32_t index, bool image) const;
  std::vector<Physical> physical_;
  std::vector<std::string> names_;
};

struct ExecuteContext {
  GpuContext& gpu;
  VkCommandBuffer cmd;
  TransientPool& transients;
  GpuTimer* timer = nullptr;  // optional: one timestamp pair per pass
};

struct NoPassData {};

class RenderGraph {
 public:
  RenderGraph() = default;
  RenderGraph(const RenderGraph&) = delete;
  RenderGraph& operator=(const RenderGraph&) = delete;

  // A transient that a later pass writes first (e.g. with LoadOp::Clear);
  // PassBuilder::createImage does the same inside a setup.
  ImageHandle createImage(std::string name, const ImageDesc& desc);
  BufferHandle createBuffer(std::string name, const BufferDesc& desc);
  ImageHandle importImage(std::string name, const ImportedImage& image);
  BufferHandle importBuffer(std::string name, const ImportedBuffer& buffer);

  template <typename Data, typename Setup, typename Execute>
  const Data& addPass(std::string name, Setup&& setup, Execute&& execute) {
    auto data = std::make_shared<Data>();
    const uint32_t pass = beginPass(std::move(name));
    PassBuilder builder(*this, pass);
    setup(builder, *data);
    passes_[pass].run = [data, execute = std::forward<Execute>(execute)](const PassResources& resources,
                                                                        VkCommandBuffer cmd) {
      execute(resources, *data, cmd);
    };
    return *data;
  }

  // Culls, orders, computes lifetimes and barriers. Pure: needs no GPU.
  // Throws std::logic_error for inconsistent declarations.
  const CompiledGraph& compile();
  // Records every kept pass into ctx.cmd (compiles first if needed) and
  // writes the final states back into the imported resources.
  void execute(const ExecuteContext& ctx);

  // The description of an image resource (transient or imported), for sizing dependants. A copy: a reference
  // into the graph would dangle once the next resource is added (readback passes read freed memory that way).
  ImageDesc imageDesc(ImageHandle image) const;
  BufferDesc bufferDesc(BufferHandle buffer) const;

  std::string_view passName(uint32_t pass) const { return passes_[pass].name; }
  uint32_t passCount() const { return static_cast<uint32_t>(passes_.size()); }
  // The graph in Graphviz dot form, culled passes dashed (docs and debugging).
  std::string toDot();

 private:
  friend class PassBuilder;

  struct Use {
    uint32_t resource;
    uint32_t version;  // the version read, or for writes the version produced
    Access access;
    bool write;
    bool readsPrevious;  // needs the contents of the version before (reads, read-writes, loads)
    bool discard;        // an attachment write that drops the previous contents (clear, don't care)
  };
  struct Attachment {
    uint32_t resource;
    LoadOp load;
    VkClearValue clear;
  };
  struct PassNode {
    std::string name;
    std::vector<Use> uses;
    std::vector<Attachment> colorAttachments;
    bool hasDepth = false;
    bool depthWrites = false;
    Attachment depth{};
    bool sideEffect = false;
    std::function<void(const PassResources&, VkCommandBuffer)> run;
  };
  struct ResourceNode {
    std::string name;
    bool image = true;
    bool imported = false;
    ImageDesc imageDesc;
    BufferDesc bufferDesc;
    ImportedImage importedImage;
    ImportedBuffer importedBuffer;
    uint32_t version = 0;
    std::vector<uint32_t> writers;  // writers[v - 1] is the pass that produced version v
  };

  uint32_t beginPass(std::string name);
  uint32_t addResource(ResourceNode node);
  void checkSingleImport(const std::string& name, uint64_t handle, bool image) const;
  // Checks a handle used by `pass` and returns its resource.
  ResourceNode& resolve(uint32_t pass, uint32_t index, uint32_t version, bool image, const char* verb);
  Use& declare(uint32_t pass, uint32_t index, uint32_t version, bool image, Access access, bool write,
               bool viaAttachmentCall = false, LoadOp load = LoadOp::Load);
  [[noreturn]] void misuse(uint32_t pass, const std::string& resource, const std::string& problem) const;

  // compile() steps, in order (graph_compiler.cpp).
  std::vector<bool> findNeededPasses() const;
  void orderPasses(const std::vector<bool>& needed);
  void computeLifetimes();
  void assignTransientSlots();
  void checkAttachments() const;
  void placeBarriers();
  // execute() steps (graph_executor.cpp).
  PassResources bindPhysicalResources(TransientPool& transients) const;
  void recordPass(const ExecuteContext& ctx, const CompiledPass& compiled, const PassResources& resources);
  void recordBarriers(const VulkanFunctions& vk, VkCommandBuffer cmd, const std::vector<GraphBarrier>& barriers,
                      const PassResources& resources) const;

  std::vector<PassNode> passes_;
  std::vector<ResourceNode> resources_;
  CompiledGraph compiled_;
  bool isCompiled_ = false;
};

}  // namespace engine
