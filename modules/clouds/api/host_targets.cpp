#include "modules/clouds/api/host_targets.h"

#include <string>
#include <utility>

#include "engine/core/input_error.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "modules/clouds/api/api_errors.h"

namespace clouds::api {
namespace {

bool isDepthFormat(VkFormat format) { return (engine::aspectOf(format) & VK_IMAGE_ASPECT_DEPTH_BIT) != 0; }

// Layouts a target may be in before or after the module's commands.
bool usableLayout(VkImageLayout layout, bool before) {
  switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED: return before;  // the contents are then undefined: only sensible for nothing
    case VK_IMAGE_LAYOUT_PREINITIALIZED: return false;
    default: return true;
  }
}

// The usage a layout needs (Vulkan's rule for layout transitions), or 0 for none.
VkImageUsageFlags usageForLayout(VkImageLayout layout, const char*& usageName) {
  switch (layout) {
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
      usageName = "VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT";
      return VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL:
    case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL:
    case VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL:
      usageName = "VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT";
      return VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
      usageName = "VK_IMAGE_USAGE_SAMPLED_BIT";
      return VK_IMAGE_USAGE_SAMPLED_BIT;
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
      usageName = "VK_IMAGE_USAGE_TRANSFER_SRC_BIT";
      return VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
      usageName = "VK_IMAGE_USAGE_TRANSFER_DST_BIT";
      return VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    default:
      return 0;
  }
}

void checkLayout(const std::string& where, VkImageLayout layout, VkImageUsageFlags usage, const char* which) {
  const char* usageName = "";
  const VkImageUsageFlags needed = usageForLayout(layout, usageName);
  if ((usage & needed) != needed)
    throw UsageError(where + ": " + which + " " + std::to_string(layout) + " needs " + usageName + " in the image's usage");
}

void checkImage(const vkclouds::TargetImage& target, const char* name) {
  const std::string where = std::string("targets.") + name;
  if (target.image == VK_NULL_HANDLE || target.view == VK_NULL_HANDLE)
    throw engine::InputError(where + ": image and view must not be null");
  if (target.width == 0 || target.height == 0)
    throw engine::InputError(where + ": size " + std::to_string(target.width) + "x" + std::to_string(target.height) +
                             " is empty");
  if (!usableLayout(target.layoutBefore, true) || !usableLayout(target.layoutAfter, false))
    throw UsageError(where + ": layoutAfter must be a defined layout and neither layout VK_IMAGE_LAYOUT_PREINITIALIZED");
}

}  // namespace

void checkTargets(const engine::GpuContext& gpu, const vkclouds::Targets& targets) {
  checkImage(targets.color, "color");
  checkImage(targets.depth, "depth");
  const vkclouds::TargetImage& color = targets.color;
  const vkclouds::TargetImage& depth = targets.depth;
  if (color.width != depth.width || color.height != depth.height)
    throw engine::InputError("targets: colour " + std::to_string(color.width) + "x" + std::to_string(color.height) +
                             " and depth " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                             " differ in size");
  if (isDepthFormat(color.format))
    throw engine::InputError("targets.color: format " + std::to_string(color.format) + " is a depth format");
  if (!isDepthFormat(depth.format))
    throw engine::InputError("targets.depth: format " + std::to_string(depth.format) + " is not a depth format");
  if (!(color.usage & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT))
    throw engine::InputError("targets.color: the clouds blend into it as a colour attachment: usage needs "
                             "VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT");
  if (!(depth.usage & VK_IMAGE_USAGE_SAMPLED_BIT))
    throw engine::InputError("targets.depth: the clouds read it in their shaders: usage needs VK_IMAGE_USAGE_SAMPLED_BIT");

  for (const auto& [target, where] : {std::pair{&color, "targets.color"}, std::pair{&depth, "targets.depth"}}) {
    checkLayout(where, target->layoutBefore, target->usage, "layoutBefore");
    checkLayout(where, target->layoutAfter, target->usage, "layoutAfter");
  }

  const VkFormatProperties& colorFeatures = gpu.formatProperties(color.format);
  const VkFormatProperties& depthFeatures = gpu.formatProperties(depth.format);
  if (!(colorFeatures.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
    throw UsageError("targets.color: format " + std::to_string(color.format) +
                     " cannot be blended into on this device (the clouds composite by blending)");
  if (!(depthFeatures.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
    throw UsageError("targets.depth: format " + std::to_string(depth.format) + " cannot be sampled on this device");
}

ImportedTargets importTargets(engine::RenderGraph& graph, const vkclouds::Targets& targets,
                              engine::ResourceState& colorState, engine::ResourceState& depthState) {
  auto import = [&graph](const vkclouds::TargetImage& t, const char* name, engine::ResourceState& state) {
    // What came before: the graph's first barrier waits for it.
    state = engine::ResourceState{t.layoutBefore, t.stagesBefore, t.accessBefore, 0, 0, 0};
    engine::ImportedImage imported;
    imported.image = t.image;
    imported.view = t.view;
    imported.desc = engine::ImageDesc::image2D(t.width, t.height, t.format, t.usage);
    imported.state = &state;
    imported.hasHandOff = true;
    imported.handOff = {t.layoutAfter, t.stagesAfter, t.accessAfter};
    return graph.importImage(name, imported);
  };
  return {import(targets.color, "host colour", colorState), import(targets.depth, "host depth", depthState)};
}

}  // namespace clouds::api
