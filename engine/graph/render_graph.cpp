#include "engine/graph/render_graph.h"

#include <stdexcept>

namespace engine {

// ---- declaration --------------------------------------------------------------------------------

uint32_t RenderGraph::beginPass(std::string name) {
  isCompiled_ = false;
  passes_.push_back(PassNode{});
  passes_.back().name = std::move(name);
  return static_cast<uint32_t>(passes_.size() - 1);
}

uint32_t RenderGraph::addResource(ResourceNode node) {
  isCompiled_ = false;
  resources_.push_back(std::move(node));
  return static_cast<uint32_t>(resources_.size() - 1);
}

// Importing one Vulkan object twice would give it two independent barrier
// histories, so hazards between them would go unsynchronised.
void RenderGraph::checkSingleImport(const std::string& name, uint64_t handle, bool image) const {
  if (handle == 0) return;
  for (const ResourceNode& node : resources_) {
    if (!node.imported || node.image != image) continue;
    const uint64_t other = image ? reinterpret_cast<uint64_t>(node.importedImage.image)
                                 : reinterpret_cast<uint64_t>(node.importedBuffer.buffer);
    if (other == handle)
      throw std::logic_error("render graph: '" + name + "' imports the same Vulkan " + (image ? "image" : "buffer") +
                             " as '" + node.name + "'; import a resource once per graph and pass its handle along");
  }
}

ImageHandle RenderGraph::importImage(std::string name, const ImportedImage& image) {
  if (image.state == nullptr) throw std::logic_error("imported image '" + name + "' has no state to track");
  checkSingleImport(name, reinterpret_cast<uint64_t>(image.image), true);
  ResourceNode node;
  node.name = std::move(name);
  node.image = true;
  node.imported = true;
  node.imageDesc = image.desc;
  node.importedImage = image;
  return {addResource(std::move(node)), 0};
}

BufferHandle RenderGraph::importBuffer(std::string name, const ImportedBuffer& buffer) {
  if (buffer.state == nullptr) throw std::logic_error("imported buffer '" + name + "' has no state to track");
  checkSingleImport(name, reinterpret_cast<uint64_t>(buffer.buffer), false);
  ResourceNode node;
  node.name = std::move(name);
  node.image = false;
  node.imported = true;
  node.bufferDesc = buffer.desc;
  node.importedBuffer = buffer;
  return {addResource(std::move(node)), 0};
}

ImageDesc RenderGraph::imageDesc(ImageHandle image) const {
  if (image.index >= resources_.size() || !resources_[image.index].image)
    throw std::logic_error("render graph: imageDesc() of an invalid image handle");
  return resources_[image.index].imageDesc;
}

BufferDesc RenderGraph::bufferDesc(BufferHandle buffer) const {
  if (buffer.index >= resources_.size() || resources_[buffer.index].image)
    throw std::logic_error("render graph: bufferDesc() of an invalid buffer handle");
  return resources_[buffer.index].bufferDesc;
}

void RenderGraph::misuse(uint32_t pass, const std::string& resource, const std::string& problem) const {
  throw std::logic_error("render graph: pass '" + passes_[pass].name + "'" +
                         (resource.empty() ? std::string() : ", resource '" + resource + "'") + ": " + problem);
}

RenderGraph::ResourceNode& RenderGraph::resolve(uint32_t pass, uint32_t index, uint32_t version, bool image,
                                                const char* verb) {
  if (index >= resources_.size())
    misuse(pass, "", std::string("cannot ") + verb + " through an invalid handle (index " + std::to_string(index) + ")");
  ResourceNode& node = resources_[index];
  if (node.image != image)
    misuse(pass, node.name, std::string("a ") + (image ? "buffer" : "image") + " handle was used as an " +
                                (image ? "image" : "buffer") + " handle");
  if (version != node.version) {
    const std::string writer = node.writers.empty() ? "?" : passes_[node.writers.back()].name;
    misuse(pass, node.name, std::string("cannot ") + verb + " through a stale handle (version " +
                                std::to_string(version) + "; pass '" + writer + "' has since written version " +
                                std::to_string(node.version) + "): use the handle its write() returned");
  }
  return node;
}

// `load` only matters for attachments: Load reads the previous contents.
RenderGraph::Use& RenderGraph::declare(uint32_t pass, uint32_t index, uint32_t version, bool image, Access access,
                                       bool write, bool viaAttachmentCall, LoadOp load) {
  ResourceNode& node = resolve(pass, index, version, image, write ? "write" : "read");
  if (static_cast<uint32_t>(access) >= kAccessCount)
    misuse(pass, node.name, "unknown render-graph access value " + std::to_string(static_cast<uint32_t>(access)));
  const AccessInfo& info = accessInfo(access);
  if (image ? !info.appliesToImages : !info.appliesToBuffers)
    misuse(pass, node.name, std::string("access ") + info.name + " does not apply to " + (image ? "images" : "buffers"));
  if (write && !info.writes)
    misuse(pass, node.name, std::string("access ") + info.name + " only reads; declare it with read()");
  if (!write && !info.reads)
    misuse(pass, node.name, std::string("access ") + info.name + " writes; declare it with write()");
  const bool attachmentAccess =
      access == Access::ColorAttachment || access == Access::DepthAttachment || access == Access::DepthAttachmentRead;
  if (attachmentAccess && !viaAttachmentCall)
    misuse(pass, node.name, std::string("access ") + info.name +
                                " is declared with colorAttachment(), depthAttachment() or depthTest()");
  for (const Use& use : passes_[pass].uses)
    if (use.resource == index)
      misuse(pass, node.name, "declared twice in one pass; use one access (e.g. a ReadWrite one)");
  const bool attachment = access == Access::ColorAttachment || access == Access::DepthAttachment;
  const bool discard = attachment && load != LoadOp::Load;
  const bool readsPrevious = !write || info.reads || (attachment && !discard);
  if (readsPrevious && !node.imported && node.version == 0)
    misuse(pass, node.name, "is read but no pass has written it");
  // A texel view is made for a Vulkan buffer: a transient has none to make it for.
  if (!image && !node.imported && (info.accesses & VK_ACCESS_2_SHADER_SAMPLED_READ_BIT))
    misuse(pass, node.name, std::string("access ") + info.name +
                                " reads a buffer through a texel view, which needs an imported buffer, not a transient");
  if (node.imported && (image ? (node.imageDesc.usage & info.imageUsage) != info.imageUsage
                               : (node.bufferDesc.usage & info.bufferUsage) != info.bufferUsage))
    misuse(pass, node.name, std::string("the imported resource lacks the usage flags access ") + info.name + " needs");

  uint32_t usedVersion = version;
  if (write) {
    node.writers.push_back(pass);
    usedVersion = ++node.version;
  }
  isCompiled_ = false;
  return passes_[pass].uses.emplace_back(Use{index, usedVersion, access, write, readsPrevious, discard});
}

ImageHandle RenderGraph::createImage(std::string name, const ImageDesc& desc) {
  ResourceNode node;
  node.name = std::move(name);
  node.image = true;
  node.imageDesc = desc;
  return {addResource(std::move(node)), 0};
}

BufferHandle RenderGraph::createBuffer(std::string name, const BufferDesc& desc) {
  ResourceNode node;
  node.name = std::move(name);
  node.image = false;
  node.bufferDesc = desc;
  return {addResource(std::move(node)), 0};
}

ImageHandle PassBuilder::createImage(std::string name, const ImageDesc& desc) {
  return graph_.createImage(std::move(name), desc);
}

BufferHandle PassBuilder::createBuffer(std::string name, const BufferDesc& desc) {
  return graph_.createBuffer(std::move(name), desc);
}

ImageHandle PassBuilder::read(ImageHandle image, Access access) {
  graph_.declare(pass_, image.index, image.version, true, access, false);
  return image;
}

BufferHandle PassBuilder::read(BufferHandle buffer, Access access) {
  graph_.declare(pass_, buffer.index, buffer.version, false, access, false);
  return buffer;
}

ImageHandle PassBuilder::write(ImageHandle image, Access access) {
  const auto& use = graph_.declare(pass_, image.index, image.version, true, access, true);
  return {image.index, use.version};
}

BufferHandle PassBuilder::write(BufferHandle buffer, Access access) {
  const auto& use = graph_.declare(pass_, buffer.index, buffer.version, false, access, true);
  return {buffer.index, use.version};
}

ImageHandle PassBuilder::colorAttachment(ImageHandle image, LoadOp load, VkClearColorValue clear) {
  const auto& use = graph_.declare(pass_, image.index, image.version, true, Access::ColorAttachment, true, true, load);
  VkClearValue value;
  value.color = clear;
  graph_.passes_[pass_].colorAttachments.push_back({image.index, load, value});
  return {image.index, use.version};
}

ImageHandle PassBuilder::depthAttachment(ImageHandle image, LoadOp load, float clearDepth) {
  RenderGraph::PassNode& pass = graph_.passes_[pass_];
  if (pass.hasDepth) graph_.misuse(pass_, "", "has two depth attachments");
  const auto& use = graph_.declare(pass_, image.index, image.version, true, Access::DepthAttachment, true, true, load);
  VkClearValue value;
  value.depthStencil = {clearDepth, 0};
  pass.hasDepth = true;
  pass.depthWrites = true;
  pass.depth = {image.index, load, value};
  return {image.index, use.version};
}

ImageHandle PassBuilder::depthTest(ImageHandle image) {
  RenderGraph::PassNode& pass = graph_.passes_[pass_];
  if (pass.hasDepth) graph_.misuse(pass_, "", "has two depth attachments");
  graph_.declare(pass_, image.index, image.version, true, Access::DepthAttachmentRead, false, true);
  pass.hasDepth = true;
  pass.depthWrites = false;
  pass.depth = {image.index, LoadOp::Load, VkClearValue{}};
  return image;
}

void PassBuilder::sideEffect() { graph_.passes_[pass_].sideEffect = true; }

// ---- execution-time lookups ---------------------------------------------------------------------

const PassResources::Physical& PassResources::at(uint32_t index, bool image) const {
  if (index >= physical_.size()) throw std::logic_error("render graph: execute used an invalid handle");
  const Physical& physical = physical_[index];
  if (image ? physical.image == VK_NULL_HANDLE : physical.buffer == VK_NULL_HANDLE)
    throw std::logic_error("render graph: '" + names_[index] +
                           "' was not declared by this pass's setup or has no GPU resource");
  return physical;
}

VkImage PassResources::image(ImageHandle handle) const { return at(handle.index, true).image; }
VkImageView PassResources::view(ImageHandle handle) const { return at(handle.index, true).view; }
const ImageDesc& PassResources::imageDesc(ImageHandle handle) const { return at(handle.index, true).imageDesc; }
VkBuffer PassResources::buffer(BufferHandle handle) const { return at(handle.index, false).buffer; }
VkDeviceSize PassResources::size(BufferHandle handle) const { return at(handle.index, false).bufferDesc.size; }

}  // namespace engine
