// RenderGraph::execute(): physical resources, barriers, rendering scopes,
// labels and timestamps around each kept pass.
#include <stdexcept>

#include "engine/gpu/context.h"
#include "engine/gpu/gpu_timer.h"
#include "engine/graph/render_graph.h"
#include "engine/graph/transient_pool.h"

namespace engine {

void RenderGraph::recordBarriers(const VulkanFunctions& vk, VkCommandBuffer cmd, const std::vector<GraphBarrier>& barriers,
                                 const PassResources& resources) const {
  if (barriers.empty()) return;
  std::vector<VkImageMemoryBarrier2> images;
  std::vector<VkBufferMemoryBarrier2> buffers;
  for (const GraphBarrier& b : barriers) {
    if (b.image) {
      const PassResources::Physical& physical = resources.at(b.resource, true);
      VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
      barrier.srcStageMask = b.srcStages;
      barrier.srcAccessMask = b.srcAccesses;
      barrier.dstStageMask = b.dstStages;
      barrier.dstAccessMask = b.dstAccesses;
      barrier.oldLayout = b.oldLayout;
      barrier.newLayout = b.newLayout;
      barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      barrier.image = physical.image;
      barrier.subresourceRange = {aspectOf(physical.imageDesc.format), 0, physical.imageDesc.mipLevels, 0, 1};
      images.push_back(barrier);
    } else {
      VkBufferMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
      barrier.srcStageMask = b.srcStages;
      barrier.srcAccessMask = b.srcAccesses;
      barrier.dstStageMask = b.dstStages;
      barrier.dstAccessMask = b.dstAccesses;
      barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      barrier.buffer = resources.at(b.resource, false).buffer;
      barrier.size = VK_WHOLE_SIZE;
      buffers.push_back(barrier);
    }
  }
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = static_cast<uint32_t>(images.size());
  dependency.pImageMemoryBarriers = images.data();
  dependency.bufferMemoryBarrierCount = static_cast<uint32_t>(buffers.size());
  dependency.pBufferMemoryBarriers = buffers.data();
  vk.CmdPipelineBarrier2(cmd, &dependency);
}

namespace {

VkAttachmentLoadOp loadOpOf(LoadOp load) {
  switch (load) {
    case LoadOp::Load:
      return VK_ATTACHMENT_LOAD_OP_LOAD;
    case LoadOp::Clear:
      return VK_ATTACHMENT_LOAD_OP_CLEAR;
    case LoadOp::DontCare:
      return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  }
  return VK_ATTACHMENT_LOAD_OP_LOAD;
}

}  // namespace

PassResources RenderGraph::bindPhysicalResources(TransientPool& transients) const {
  PassResources resources;
  resources.physical_.resize(resources_.size());
  resources.names_.resize(resources_.size());
  std::vector<const Image*> slotImages(compiled_.transientSlots.size(), nullptr);
  std::vector<const Buffer*> slotBuffers(compiled_.transientSlots.size(), nullptr);
  for (uint32_t s = 0; s < compiled_.transientSlots.size(); ++s) {
    const TransientSlot& slot = compiled_.transientSlots[s];
    std::string tenants;
    for (uint32_t r = 0; r < resources_.size(); ++r)
      if (compiled_.slots[r] == s) tenants += (tenants.empty() ? "" : "+") + resources_[r].name;
    if (slot.image)
      slotImages[s] = &transients.acquireImage(slot.imageDesc, tenants);
    else
      slotBuffers[s] = &transients.acquireBuffer(slot.bufferDesc, tenants);
  }
  for (uint32_t r = 0; r < resources_.size(); ++r) {
    const ResourceNode& node = resources_[r];
    PassResources::Physical& physical = resources.physical_[r];
    resources.names_[r] = node.name;
    if (node.imported) {
      physical.image = node.importedImage.image;
      physical.view = node.importedImage.view;
      physical.imageDesc = node.importedImage.desc;
      physical.buffer = node.importedBuffer.buffer;
      physical.bufferDesc = node.importedBuffer.desc;
    } else if (const uint32_t slot = compiled_.slots[r]; slot != UINT32_MAX) {
      if (slotImages[slot]) {
        physical.image = slotImages[slot]->get();
        physical.view = slotImages[slot]->view();
        physical.imageDesc = slotImages[slot]->desc();
      } else {
        physical.buffer = slotBuffers[slot]->get();
        physical.bufferDesc = slotBuffers[slot]->desc();
      }
    }
  }
  return resources;
}

void RenderGraph::recordPass(const ExecuteContext& ctx, const CompiledPass& compiled,
                             const PassResources& resources) {
  const PassNode& pass = passes_[compiled.pass];
  ScopedLabel label(ctx.gpu, ctx.cmd, pass.name);
  const uint32_t scope = ctx.timer ? ctx.timer->begin(ctx.cmd, pass.name) : UINT32_MAX;
  recordBarriers(ctx.gpu.vk(), ctx.cmd, compiled.barriers, resources);

  const bool raster = !pass.colorAttachments.empty() || pass.hasDepth;
  if (raster) {
    std::vector<VkRenderingAttachmentInfo> colors;
    for (const Attachment& a : pass.colorAttachments) {
      VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      info.imageView = resources.at(a.resource, true).view;
      info.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      info.loadOp = loadOpOf(a.load);
      info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      info.clearValue = a.clear;
      colors.push_back(info);
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    if (pass.hasDepth) {
      depth.imageView = resources.at(pass.depth.resource, true).view;
      depth.imageLayout = pass.depthWrites ? VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
      depth.loadOp = loadOpOf(pass.depth.load);
      depth.storeOp = pass.depthWrites ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_NONE;
      depth.clearValue = pass.depth.clear;
    }
    const uint32_t first = pass.colorAttachments.empty() ? pass.depth.resource : pass.colorAttachments[0].resource;
    const VkExtent3D extent = resources.at(first, true).imageDesc.extent;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {extent.width, extent.height}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = static_cast<uint32_t>(colors.size());
    rendering.pColorAttachments = colors.data();
    rendering.pDepthAttachment = pass.hasDepth ? &depth : nullptr;
    ctx.gpu.vk().CmdBeginRendering(ctx.cmd, &rendering);
    const VkViewport viewport{0, 0, static_cast<float>(extent.width), static_cast<float>(extent.height), 0, 1};
    ctx.gpu.vk().CmdSetViewport(ctx.cmd, 0, 1, &viewport);
    ctx.gpu.vk().CmdSetScissor(ctx.cmd, 0, 1, &rendering.renderArea);
  }
  pass.run(resources, ctx.cmd);
  if (raster) ctx.gpu.vk().CmdEndRendering(ctx.cmd);
  if (ctx.timer) ctx.timer->end(ctx.cmd, scope);
}

void RenderGraph::execute(const ExecuteContext& ctx) {
  if (!isCompiled_) compile();
  ctx.transients.beginFrame();
  const PassResources resources = bindPhysicalResources(ctx.transients);
  for (const CompiledPass& compiled : compiled_.passes) recordPass(ctx, compiled, resources);
  recordBarriers(ctx.gpu.vk(), ctx.cmd, compiled_.finalBarriers, resources);
  for (uint32_t r = 0; r < resources_.size(); ++r) {
    ResourceNode& node = resources_[r];
    if (node.imported) *(node.image ? node.importedImage.state : node.importedBuffer.state) = compiled_.finalStates[r];
  }
}

}  // namespace engine
