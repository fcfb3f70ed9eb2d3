#pragma once
// A host of the public API for tests: its own colour and depth images, cleared
// with transfers and handed to the module in TRANSFER_DST, and a view of them.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "vkclouds/vkclouds.h"

namespace api_test {

inline constexpr uint32_t kWidth = 64, kHeight = 40;
inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
inline const VkClearColorValue kSky{{0.25f, 0.4f, 0.7f, 1.0f}};

// The host's two images, cleared with transfers and left for the module in TRANSFER_DST.
struct HostImages {
  explicit HostImages(engine::GpuContext& context)
      : vk(context.vk()),
        color(context, engine::ImageDesc::image2D(kWidth, kHeight, kColorFormat, kColorUsage), "host colour"),
        depth(context, engine::ImageDesc::image2D(kWidth, kHeight, VK_FORMAT_D32_SFLOAT, kDepthUsage), "host depth") {}

  void clear(VkCommandBuffer cmd, float depthValue) const {
    const VkImageSubresourceRange colorRange{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    const VkImageSubresourceRange depthRange{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    for (const engine::Image* image : {&color, &depth})
      engine::imageBarrier(vk, cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vkCmdClearColorImage(cmd, color.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &kSky, 1, &colorRange);
    const VkClearDepthStencilValue clearDepth{depthValue, 0};
    vkCmdClearDepthStencilImage(cmd, depth.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clearDepth, 1, &depthRange);
  }

  vkclouds::Targets targets() const {
    auto target = [](const engine::Image& image, VkImageUsageFlags usage, VkImageLayout after) {
      vkclouds::TargetImage t;
      t.image = image.get();
      t.view = image.view();
      t.format = image.format();
      t.usage = usage;
      t.width = kWidth;
      t.height = kHeight;
      t.layoutBefore = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
      t.stagesBefore = VK_PIPELINE_STAGE_2_CLEAR_BIT;
      t.accessBefore = VK_ACCESS_2_TRANSFER_WRITE_BIT;
      t.layoutAfter = after;
      t.stagesAfter = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
      t.accessAfter = VK_ACCESS_2_TRANSFER_READ_BIT;
      return t;
    };
    return {target(color, kColorUsage, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL),
            target(depth, kDepthUsage, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)};
  }

  static constexpr VkImageUsageFlags kColorUsage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  static constexpr VkImageUsageFlags kDepthUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  const engine::VulkanFunctions& vk;
  engine::Image color, depth;
};

// From 1 km up looking along `forward` (north, -z, by default: at the static cloud 2 km away), with either depth convention.
inline vkclouds::View viewWith(vkclouds::DepthDirection direction, glm::vec3 forward = {0.0f, 0.1f, -1.0f}) {
  const glm::vec3 eye(0.0f, 1000.0f, 0.0f);
  const glm::mat4 view = glm::lookAt(eye, eye + forward, glm::vec3(0.0f, 1.0f, 0.0f));
  const float fovY = glm::radians(50.0f), aspect = static_cast<float>(kWidth) / kHeight;
  glm::mat4 projection;
  if (direction == vkclouds::DepthDirection::Standard) {
    projection = glm::perspectiveRH_ZO(fovY, aspect, 0.5f, 20000.0f);  // finite far plane
  } else {
    projection = glm::mat4(0.0f);  // reversed, infinite: depth = near / distance
    projection[0][0] = 1.0f / (std::tan(fovY / 2) * aspect);
    projection[1][1] = 1.0f / std::tan(fovY / 2);
    projection[2][3] = -1.0f;
    projection[3][2] = 0.5f;
  }
  projection[1][1] *= -1.0f;  // Vulkan's clip space has y down
  vkclouds::View v;
  std::copy_n(glm::value_ptr(view), 16, v.view);
  std::copy_n(glm::value_ptr(projection), 16, v.projection);
  v.cameraPosition = {eye.x, eye.y, eye.z};
  v.depth = direction;
  v.infiniteFar = direction == vkclouds::DepthDirection::Reversed;
  v.sunDirection = {0.3f, 0.8f, 0.2f};
  v.sunRadiance = {0.6f, 0.6f, 0.55f};
  return v;
}

}  // namespace api_test
