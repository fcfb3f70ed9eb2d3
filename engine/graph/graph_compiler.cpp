// RenderGraph::compile(): culling, order, lifetimes, transient slots and barriers.
#include <algorithm>
#include <stdexcept>

#include "engine/graph/render_graph.h"

namespace engine {
namespace {

constexpr VkAccessFlags2 kWriteAccesses = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                          VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
                                          VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_SHADER_WRITE_BIT;

// Advances `state` through one access and returns the barrier that access
// needs, if any. `discard` means the previous contents may be dropped.
bool transition(ResourceState& state, bool image, const AccessInfo& access, bool write, bool discard,
                GraphBarrier& barrier) {
  const bool layoutChange = image && access.layout != state.layout;
  barrier.image = image;
  barrier.dstStages = access.stages;
  barrier.dstAccesses = access.accesses;
  barrier.oldLayout = image ? (discard ? VK_IMAGE_LAYOUT_UNDEFINED : state.layout) : VK_IMAGE_LAYOUT_UNDEFINED;
  barrier.newLayout = image ? access.layout : VK_IMAGE_LAYOUT_UNDEFINED;

  if (write) {
    // Write after write or read (or a first write that changes the layout).
    const bool touched = state.writeStages != 0 || state.readStages != 0;
    const bool needed = touched || layoutChange;
    barrier.srcStages = state.writeStages | state.readStages;
    barrier.srcAccesses = state.writeAccesses;
    state = ResourceState{access.layout, access.stages, access.accesses & kWriteAccesses, 0, 0, 0};
    if (!image) state.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    return needed;
  }
  if (layoutChange) {
    // A layout transition is itself a write, visible to this access once done.
    barrier.srcStages = state.writeStages | state.readStages;
    barrier.srcAccesses = state.writeAccesses;
    state = ResourceState{access.layout, access.stages, 0, access.stages, access.stages, access.accesses};
    return true;
  }
  const bool unseen = (access.stages & ~state.visibleStages) || (access.accesses & ~state.visibleAccesses);
  state.readStages |= access.stages;
  if (state.writeStages == 0 || !unseen) return false;
  // Read after write: make the write visible to this stage and access.
  barrier.srcStages = state.writeStages;
  barrier.srcAccesses = state.writeAccesses;
  state.visibleStages |= access.stages;
  state.visibleAccesses |= access.accesses;
  return true;
}

}  // namespace

const CompiledGraph& RenderGraph::compile() {
  if (isCompiled_) return compiled_;  // declarations unchanged since the last compile
  compiled_ = CompiledGraph{};
  orderPasses(findNeededPasses());
  computeLifetimes();
  checkAttachments();
  assignTransientSlots();
  placeBarriers();
  isCompiled_ = true;
  return compiled_;
}

// A pass is needed when it has a side effect, writes an imported resource,
// or writes a version that a needed pass reads.
std::vector<bool> RenderGraph::findNeededPasses() const {
  std::vector<bool> needed(passes_.size(), false);
  std::vector<uint32_t> work;
  for (uint32_t p = 0; p < passes_.size(); ++p) {
    const PassNode& pass = passes_[p];
    const bool writesImport = std::any_of(pass.uses.begin(), pass.uses.end(),
                                          [&](const Use& u) { return u.write && resources_[u.resource].imported; });
    if (pass.sideEffect || writesImport) {
      needed[p] = true;
      work.push_back(p);
    }
  }
  while (!work.empty()) {
    const PassNode& pass = passes_[work.back()];
    work.pop_back();
    for (const Use& use : pass.uses) {
      if (!use.readsPrevious) continue;
      const uint32_t version = use.write ? use.version - 1 : use.version;
      if (version == 0) continue;  // imported contents, no pass to keep
      const uint32_t writer = resources_[use.resource].writers[version - 1];
      if (!needed[writer]) {
        needed[writer] = true;
        work.push_back(writer);
      }
    }
  }
  return needed;
}

// Declaration order is a valid order: a pass can only read versions that
// earlier passes wrote.
void RenderGraph::orderPasses(const std::vector<bool>& needed) {
  for (uint32_t p = 0; p < passes_.size(); ++p) {
    if (needed[p])
      compiled_.passes.push_back({p, {}});
    else
      compiled_.culled.push_back(p);
  }
}

void RenderGraph::computeLifetimes() {
  compiled_.lifetimes.assign(resources_.size(), Lifetime{});
  for (uint32_t position = 0; position < compiled_.passes.size(); ++position) {
    for (const Use& use : passes_[compiled_.passes[position].pass].uses) {
      Lifetime& lifetime = compiled_.lifetimes[use.resource];
      lifetime.first = std::min(lifetime.first, position);
      lifetime.last = std::max(lifetime.last, position);
    }
  }
}

void RenderGraph::checkAttachments() const {
  for (const CompiledPass& compiled : compiled_.passes) {
    const PassNode& pass = passes_[compiled.pass];
    std::vector<uint32_t> attachments;
    for (const Attachment& a : pass.colorAttachments) attachments.push_back(a.resource);
    if (pass.hasDepth) attachments.push_back(pass.depth.resource);
    for (uint32_t resource : attachments) {
      const ImageDesc& desc = resources_[resource].imageDesc;
      const ImageDesc& first = resources_[attachments.front()].imageDesc;
      if (desc.type != VK_IMAGE_TYPE_2D)
        misuse(compiled.pass, resources_[resource].name, "attachments must be 2D images");
      if (desc.extent.width != first.extent.width || desc.extent.height != first.extent.height)
        misuse(compiled.pass, resources_[resource].name, "attachments of one pass must have the same extent");
    }
  }
}

void RenderGraph::assignTransientSlots() {
  compiled_.slots.assign(resources_.size(), UINT32_MAX);
  std::vector<uint32_t> order;
  for (uint32_t r = 0; r < resources_.size(); ++r)
    if (!resources_[r].imported && compiled_.lifetimes[r].used()) order.push_back(r);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return compiled_.lifetimes[a].first < compiled_.lifetimes[b].first;
  });

  std::vector<uint32_t> slotLastUse;
  for (uint32_t r : order) {
    const ResourceNode& node = resources_[r];
    VkImageUsageFlags imageUsage = node.imageDesc.usage;
    VkBufferUsageFlags bufferUsage = node.bufferDesc.usage;
    for (const CompiledPass& compiled : compiled_.passes)
      for (const Use& use : passes_[compiled.pass].uses)
        if (use.resource == r) {
          imageUsage |= accessInfo(use.access).imageUsage;
          bufferUsage |= accessInfo(use.access).bufferUsage;
        }
    // Same shape (whatever the usage) and a tenant that is already dead: reuse.
    auto sameShape = [&](const TransientSlot& slot) {
      if (slot.image != node.image) return false;
      if (node.image) {
        ImageDesc desc = node.imageDesc;
        desc.usage = slot.imageDesc.usage;
        return desc == slot.imageDesc;
      }
      return slot.bufferDesc.size == node.bufferDesc.size && slot.bufferDesc.memory == node.bufferDesc.memory;
    };
    uint32_t slot = UINT32_MAX;
    for (uint32_t s = 0; s < compiled_.transientSlots.size() && slot == UINT32_MAX; ++s)
      if (sameShape(compiled_.transientSlots[s]) && slotLastUse[s] < compiled_.lifetimes[r].first) slot = s;
    if (slot == UINT32_MAX) {
      slot = static_cast<uint32_t>(compiled_.transientSlots.size());
      compiled_.transientSlots.push_back({node.image, node.imageDesc, node.bufferDesc});
      slotLastUse.push_back(0);
    }
    compiled_.transientSlots[slot].imageDesc.usage |= imageUsage;
    compiled_.transientSlots[slot].bufferDesc.usage |= bufferUsage;
    slotLastUse[slot] = compiled_.lifetimes[r].last;
    compiled_.slots[r] = slot;
  }
}

// Walks the kept passes in order, tracking each physical resource's state
// (imported resources start from their recorded state, transient slots from
// nothing), and records the barrier each access needs.
namespace {

GraphBarrier handOffBarrier(uint32_t resource, ResourceState& state, const ExternalState& to) {
  GraphBarrier barrier;
  barrier.resource = resource;
  barrier.image = true;
  // After every use of the frame: writes made available, reads finished before later writes.
  barrier.srcStages = state.writeStages | state.readStages;
  barrier.srcAccesses = state.writeAccesses;
  barrier.dstStages = to.stages;
  barrier.dstAccesses = to.accesses;
  barrier.oldLayout = state.layout;
  barrier.newLayout = to.layout;
  state = ResourceState{to.layout, to.stages, 0, 0, to.stages, to.accesses};
  return barrier;
}

}  // namespace

void RenderGraph::placeBarriers() {
  const auto slotCount = static_cast<uint32_t>(compiled_.transientSlots.size());
  std::vector<ResourceState> slotStates(slotCount);
  std::vector<ResourceState> importStates(resources_.size());
  for (uint32_t r = 0; r < resources_.size(); ++r) {
    const ResourceNode& node = resources_[r];
    if (node.imported) importStates[r] = node.image ? *node.importedImage.state : *node.importedBuffer.state;
  }
  auto stateOf = [&](uint32_t r) -> ResourceState& {
    return resources_[r].imported ? importStates[r] : slotStates[compiled_.slots[r]];
  };

  for (uint32_t position = 0; position < compiled_.passes.size(); ++position) {
    CompiledPass& compiled = compiled_.passes[position];
    for (const Use& use : passes_[compiled.pass].uses) {
      const ResourceNode& node = resources_[use.resource];
      const bool firstUseOfTransient = !node.imported && compiled_.lifetimes[use.resource].first == position;
      GraphBarrier barrier;
      barrier.resource = use.resource;
      if (transition(stateOf(use.resource), node.image, accessInfo(use.access), use.write,
                     use.write && (use.discard || firstUseOfTransient), barrier))
        compiled.barriers.push_back(barrier);
    }
  }

  compiled_.finalStates.assign(resources_.size(), ResourceState{});
  for (uint32_t r = 0; r < resources_.size(); ++r) {
    const ResourceNode& node = resources_[r];
    if (!node.imported) continue;
    const bool hasFinal = node.image ? node.importedImage.hasFinalAccess : node.importedBuffer.hasFinalAccess;
    if (hasFinal) {
      const Access final = node.image ? node.importedImage.finalAccess : node.importedBuffer.finalAccess;
      const AccessInfo& info = accessInfo(final);
      if (info.writes)
        throw std::logic_error("render graph: imported '" + node.name + "' has final access " + info.name +
                               ", which writes; a final access must only read");
      GraphBarrier barrier;
      barrier.resource = r;
      if (transition(importStates[r], node.image, info, false, false, barrier))
        compiled_.finalBarriers.push_back(barrier);
    }
    if (!hasFinal && node.image && node.importedImage.hasHandOff)
      compiled_.finalBarriers.push_back(handOffBarrier(r, importStates[r], node.importedImage.handOff));
    compiled_.finalStates[r] = importStates[r];
  }
}

}  // namespace engine
