// host_engine: a minimal engine that is not vkclouds' own, integrating the
// clouds module through its public API only (vkclouds/vkclouds.h): its own
// instance and device, a standard depth buffer, its own ground and sky, an
// sRGB target like a swapchain image, two frames in flight. It adds a
// simulated cloud and two static ones, moves the sun, removes a cloud
// mid-run and writes the last frame as a PNG.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "clouds_example.h"
#include "ground.h"
#include "vulkan_host.h"

namespace {

constexpr uint32_t kFramesInFlight = 2;
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

enum class CloudSet { All, Example, None };

struct Options {
  uint32_t width = 640, height = 360, frames = 24;
  std::string out = "host_engine.png";
  bool validation = false;
  CloudSet clouds = CloudSet::All;  // all: the example's cloud, two static lumps, one removed mid-run
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    auto count = [&](uint32_t low, uint32_t high) {
      const std::string text = value();
      const unsigned long n = std::strtoul(text.c_str(), nullptr, 10);
      if (text.find_first_not_of("0123456789") != std::string::npos || n < low || n > high)
        throw std::invalid_argument(arg + " must be a whole number in [" + std::to_string(low) + ", " + std::to_string(high) + "], got '" + text + "'");
      return static_cast<uint32_t>(n);
    };
    if (arg == "--width") o.width = count(16, 4096);
    else if (arg == "--height") o.height = count(16, 4096);
    else if (arg == "--frames") o.frames = count(1, 10000);
    else if (arg == "--out") o.out = value();
    else if (arg == "--validation") o.validation = true;
    else if (arg == "--clouds") {
      const std::string set = value();
      if (set == "all") o.clouds = CloudSet::All;
      else if (set == "example") o.clouds = CloudSet::Example;
      else if (set == "none") o.clouds = CloudSet::None;
      else throw std::invalid_argument("--clouds must be all, example or none, got '" + set + "'");
    }
    else throw std::invalid_argument("unknown argument '" + arg + "' (--width, --height, --frames, --out, --clouds, --validation)");
  }
  // Where the picture goes, checked before the frames are drawn.
  const std::filesystem::path folder = std::filesystem::path(o.out).parent_path();
  if (std::error_code error; !folder.empty() && !std::filesystem::is_directory(folder, error))
    throw std::invalid_argument("--out '" + o.out + "': the folder '" + folder.string() + "' does not exist");
  return o;
}

// The PNG encoded in memory, then written and flushed with every error checked (stb's own file writer reports
// none: to a full disk it "succeeds"). Returns what went wrong, or nothing.
std::string writePng(const std::string& path, VkExtent2D extent, const uint8_t* rgba) {
  std::vector<unsigned char> png;
  const auto append = [](void* context, void* data, int size) {
    auto& out = *static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out.insert(out.end(), bytes, bytes + size);
  };
  if (!stbi_write_png_to_func(append, &png, static_cast<int>(extent.width), static_cast<int>(extent.height), 4, rgba,
                              static_cast<int>(extent.width * 4)))
    return "PNG encoding failed";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return std::strerror(errno);
  const bool written = std::fwrite(png.data(), 1, png.size(), file) == png.size() && std::fflush(file) == 0;
  const int writeError = errno;
  if (std::fclose(file) != 0 || !written) return std::strerror(written ? errno : writeError);
  return {};
}

// A rounded lump of cloud, denser inside: a density the host made itself.
vkclouds::CloudDesc staticCloud(vkclouds::Vec3 center, vkclouds::Vec3 size) {
  vkclouds::CloudDesc cloud;
  cloud.isStatic = true;
  vkclouds::StaticDensity& d = cloud.staticDensity;
  d.gridX = d.gridZ = 32;
  d.gridY = 16;
  for (uint32_t z = 0; z < d.gridZ; ++z)
    for (uint32_t y = 0; y < d.gridY; ++y)
      for (uint32_t x = 0; x < d.gridX; ++x) {
        auto at = [](uint32_t i, uint32_t n) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(n); };
        const float u = at(x, d.gridX) - 0.5f, v = at(y, d.gridY) - 0.35f, w = at(z, d.gridZ) - 0.5f;
        // Bumps on the surface, so the light has something to show.
        const float bumps = 0.12f * std::sin(u * 23.0f) * std::sin(w * 19.0f + v * 7.0f);
        const float r = std::sqrt(u * u * 5.0f + v * v * 9.0f + w * w * 5.0f) + bumps;
        d.values.push_back(std::fmax(0.0f, std::fmin(0.7f, (1.0f - r) * 2.0f)));
      }
  cloud.placement.center = center;
  cloud.placement.size = size;
  return cloud;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStages, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStages,
                  VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStages;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStages;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

// The host's pass: sky and ground into this frame's images.
void drawScene(VkCommandBuffer cmd, const host::HostImage& color, const host::HostImage& depth, VkExtent2D extent,
               const host::HostCamera& camera) {
  constexpr VkPipelineStageFlags2 kDepthStages =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  // The images' last frame finished (its fence): its contents are dropped.
  imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  imageBarrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, kDepthStages,
               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colorAttachment.imageView = color.view;
  colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colorAttachment.clearValue.color = host::kSkyColor;
  VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depthAttachment.imageView = depth.view;
  depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depthAttachment.clearValue.depthStencil = {1.0f, 0};  // standard depth: nothing drawn is at the far plane
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &colorAttachment;
  rendering.pDepthAttachment = &depthAttachment;
  vkCmdBeginRendering(cmd, &rendering);
  host::drawGround(cmd, camera, extent);
  vkCmdEndRendering(cmd);
}

// The host's images as the module takes them: after the host's pass, and left for the copy out.
vkclouds::Targets targetsOf(const host::HostImage& color, const host::HostImage& depth, VkExtent2D extent) {
  vkclouds::TargetImage c{color.image, color.view, color.format, color.usage, extent.width, extent.height};
  c.layoutBefore = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  c.stagesBefore = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  c.accessBefore = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  c.layoutAfter = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  c.stagesAfter = VK_PIPELINE_STAGE_2_COPY_BIT;
  c.accessAfter = VK_ACCESS_2_TRANSFER_READ_BIT;
  vkclouds::TargetImage d{depth.image, depth.view, depth.format, depth.usage, extent.width, extent.height};
  d.layoutBefore = d.layoutAfter = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  d.stagesBefore = d.stagesAfter = VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  d.accessBefore = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  d.accessAfter = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  return {c, d};
}

int run(const Options& options) {
  host::VulkanHost vulkan(options.validation);
  std::printf("host_engine: device %s%s\n", vulkan.deviceName().c_str(), options.validation ? ", validation on" : "");
  const VkExtent2D extent{options.width, options.height};
  std::vector<host::HostImage> colors, depths;
  VkCommandBuffer commands[kFramesInFlight];
  VkFence fences[kFramesInFlight];
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = vulkan.commandPool();
  allocate.commandBufferCount = kFramesInFlight;
  host::check(vkAllocateCommandBuffers(vulkan.device(), &allocate, commands), "vkAllocateCommandBuffers");
  for (uint32_t i = 0; i < kFramesInFlight; ++i) {
    colors.push_back(vulkan.createImage(extent.width, extent.height, kColorFormat,
                                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
    depths.push_back(vulkan.createImage(extent.width, extent.height, kDepthFormat,
                                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT));
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    host::check(vkCreateFence(vulkan.device(), &fence, nullptr, &fences[i]), "vkCreateFence");
  }
  VkDeviceMemory readbackMemory;
  void* pixels = nullptr;
  const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
  VkBuffer readback = vulkan.createReadback(bytes, readbackMemory, pixels);

  int status = 0;
  {
    std::unique_ptr<vkclouds::Context> clouds = createClouds(vulkan.hostDevice());
    if (!clouds) return 1;
    vkclouds::CloudId lump, passing;
    if (options.clouds == CloudSet::All)
      for (auto [desc, id] : {std::pair{staticCloud({-2600.0f, 1100.0f, -4200.0f}, {1800.0f, 700.0f, 1800.0f}), &lump},
                              std::pair{staticCloud({2200.0f, 900.0f, -2500.0f}, {1200.0f, 500.0f, 1200.0f}), &passing}})
        if (vkclouds::Error error = clouds->addCloud(desc, *id)) {
          std::fprintf(stderr, "%s\n", error.message().c_str());
          return 1;
        }
    const host::HostCamera camera;
    for (uint32_t frame = 0; frame < options.frames && status == 0; ++frame) {
      const uint32_t slot = frame % kFramesInFlight;
      host::check(vkWaitForFences(vulkan.device(), 1, &fences[slot], VK_TRUE, UINT64_MAX), "vkWaitForFences");
      host::check(vkResetFences(vulkan.device(), 1, &fences[slot]), "vkResetFences");
      if (frame == options.frames / 2 && options.clouds == CloudSet::All) {
        // Mid-run the second lump goes: the frame still in flight may use it, the module waits it out.
        if (vkclouds::Error error = clouds->removeCloud(passing)) std::fprintf(stderr, "%s\n", error.message().c_str());
      }
      VkCommandBuffer cmd = commands[slot];
      host::check(vkResetCommandBuffer(cmd, 0), "vkResetCommandBuffer");
      VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
      host::check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
      drawScene(cmd, colors[slot], depths[slot], extent, camera);
      const float sunAzimuth = 100.0f + 2.0f * static_cast<float>(frame);  // the sun moves across the sky
      if (options.clouds == CloudSet::None)  // the scene alone, as the module would have left it
        imageBarrier(cmd, colors[slot].image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      else if (!drawClouds(*clouds, cmd, 0.1 * frame, host::cloudView(camera, extent, sunAzimuth, frame),
                           targetsOf(colors[slot], depths[slot], extent)))
        status = 1;
      if (frame + 1 == options.frames) {
        const VkBufferImageCopy region{0, 0, 0, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {0, 0, 0}, {extent.width, extent.height, 1}};
        vkCmdCopyImageToBuffer(cmd, colors[slot].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
      }
      host::check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
      VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
      submit.commandBufferCount = 1;
      submit.pCommandBuffers = &cmd;
      host::check(vkQueueSubmit(vulkan.queue(), 1, &submit, fences[slot]), "vkQueueSubmit");
    }
    host::check(vkDeviceWaitIdle(vulkan.device()), "vkDeviceWaitIdle");  // before the clouds context goes
    const vkclouds::MemoryReport memory = clouds->memory();
    std::printf("host_engine: %u cloud(s), module memory %.1f MiB in %u allocations\n", clouds->cloudCount(),
                static_cast<double>(memory.deviceBytes) / (1 << 20), memory.allocations);
  }
  if (status == 0) {
    // The clouds leave their transmittance in alpha (as any blend over this target would): a swapchain ignores it, a PNG must not.
    auto* rgba = static_cast<uint8_t*>(pixels);
    for (VkDeviceSize i = 3; i < bytes; i += 4) rgba[i] = 255;
    if (const std::string error = writePng(options.out, extent, rgba); !error.empty()) {
      std::fprintf(stderr, "host_engine: could not write '%s' (%s)\n", options.out.c_str(), error.c_str());
      status = 2;  // a place the user gave that takes no file: like a bad flag
    } else {
      std::printf("host_engine: wrote %s (%ux%u, frame %u)\n", options.out.c_str(), extent.width, extent.height, options.frames);
    }
  }
  vkDestroyBuffer(vulkan.device(), readback, nullptr);
  vkFreeMemory(vulkan.device(), readbackMemory, nullptr);
  for (uint32_t i = 0; i < kFramesInFlight; ++i) {
    vkDestroyFence(vulkan.device(), fences[i], nullptr);
    vulkan.destroyImage(colors[i]);
    vulkan.destroyImage(depths[i]);
  }
  if (options.validation) {
    std::printf("host_engine: validation: %u message(s)\n", vulkan.validationMessages());
    if (vulkan.validationMessages() > 0) status = 1;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "host_engine: %s\n", e.what());
    return 2;
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "host_engine: %s\n", e.what());
    return 1;
  }
}
