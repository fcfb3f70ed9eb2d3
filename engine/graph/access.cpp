#include "engine/graph/access.h"

#include <stdexcept>
#include <string>

namespace engine {
namespace {

constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkBufferUsageFlags kStorageBuffer = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

// Indexed by Access; the order must match the enum (checked by a unit test).
constexpr AccessInfo kAccessTable[kAccessCount] = {
    {"ComputeStorageRead", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
     VK_IMAGE_LAYOUT_GENERAL, true, false, true, true, VK_IMAGE_USAGE_STORAGE_BIT, kStorageBuffer},
    {"ComputeStorageWrite", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
     VK_IMAGE_LAYOUT_GENERAL, false, true, true, true, VK_IMAGE_USAGE_STORAGE_BIT, kStorageBuffer},
    {"ComputeStorageReadWrite", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL, true, true,
     true, true, VK_IMAGE_USAGE_STORAGE_BIT, kStorageBuffer},
    // Sampled images, and buffers read through uniform texel-buffer views.
    {"ComputeSampled", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, true, false, true, true, VK_IMAGE_USAGE_SAMPLED_BIT,
     VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
    {"FragmentSampled", VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, true, false, true, true, VK_IMAGE_USAGE_SAMPLED_BIT,
     VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
    {"FragmentStorageRead", VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
     VK_IMAGE_LAYOUT_GENERAL, true, false, true, true, VK_IMAGE_USAGE_STORAGE_BIT, kStorageBuffer},
    {"ColorAttachment", VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, false, true, true, false, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0},
    {"DepthAttachment", kDepthStages,
     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, false, true, true, false,
     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0},
    {"DepthAttachmentRead", kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
     VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, true, false, true, false,
     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0},
    {"TransferSrc", VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, true, false, true, true, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
     VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
    {"TransferDst", VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, false, true, true, true, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
     VK_BUFFER_USAGE_TRANSFER_DST_BIT},
    // The semaphore signalled at submit orders presentation after the transition.
    {"Present", VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, true, false, true,
     false, 0, 0},
    {"HostRead", VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, true, false,
     false, true, 0, 0},
    {"ComputeSampledStorageWrite", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, true, true,
     false, true, 0, kStorageBuffer | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
    {"ColorAttachmentByPass", VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, true, true, false, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0},
    {"VertexSampled", VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, true, false, true, false,
     VK_IMAGE_USAGE_SAMPLED_BIT, 0},
    {"ComputeSampledStorageReadWrite", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, true, true, false, true, 0, kStorageBuffer | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT},
};

}  // namespace

const AccessInfo& accessInfo(Access access) {
  const auto index = static_cast<uint32_t>(access);
  if (index >= kAccessCount) throw std::logic_error("unknown render-graph access value " + std::to_string(index));
  return kAccessTable[index];
}

}  // namespace engine
