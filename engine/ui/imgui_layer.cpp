#include "engine/ui/imgui_layer.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <string>

#include "engine/gpu/context.h"
#include "engine/gpu/vk_check.h"
#include "engine/platform/window.h"

namespace engine {
namespace {

// The backend reports its Vulkan results through a plain function pointer.
void checkBackendResult(VkResult result) {
  if (result != VK_SUCCESS) throwVulkanError(result, "Dear ImGui's Vulkan backend", __FILE__, __LINE__);
}

// The font atlas and nothing else: the only descriptor set the backend allocates.
DeviceHandle<VkDescriptorPool> createDescriptorPool(const GpuContext& context) {
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  const VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO, nullptr,
                                        VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT, 1, 1, &size};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(context.vk().CreateDescriptorPool(context.device(), &info, context.allocator(), &pool));
  return {context.device(), pool, context.vk().DestroyDescriptorPool, context.allocator()};
}

// One colour attachment kept as it is (load, store) in the layout the graph hands over and takes back.
DeviceHandle<VkRenderPass> createRenderPass(const GpuContext& context, VkFormat format) {
  const VkAttachmentDescription attachment{0,
                                           format,
                                           VK_SAMPLE_COUNT_1_BIT,
                                           VK_ATTACHMENT_LOAD_OP_LOAD,
                                           VK_ATTACHMENT_STORE_OP_STORE,
                                           VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                           VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                           VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                           VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &colour;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &attachment;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  VkRenderPass pass = VK_NULL_HANDLE;
  VK_CHECK(context.vk().CreateRenderPass(context.device(), &info, context.allocator(), &pass));
  context.setDebugName(pass, VK_OBJECT_TYPE_RENDER_PASS, "imgui render pass");
  return {context.device(), pass, context.vk().DestroyRenderPass, context.allocator()};
}

}  // namespace

ImGuiLayer::ImGuiLayer(GpuContext& context, Window& window, VkFormat outputFormat, uint32_t framesInFlight)
    : context_(context),
      descriptors_(createDescriptorPool(context)),
      renderPass_(createRenderPass(context, outputFormat)),
      framesInFlight_(framesInFlight) {
  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written into the working folder
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), true)) throw std::runtime_error("Dear ImGui: the GLFW backend did not start");
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = context.instance();
  info.PhysicalDevice = context.physicalDevice();
  info.Device = context.device();
  info.QueueFamily = context.queueFamily();
  info.Queue = context.queue();
  info.DescriptorPool = descriptors_.get();
  // The backend keeps ImageCount sets of vertex buffers and rewrites the oldest each frame: one more than the
  // frames in flight is never in use.
  info.MinImageCount = std::max(2u, framesInFlight + 1);
  info.ImageCount = info.MinImageCount;
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.Allocator = context.allocator();
  info.CheckVkResultFn = checkBackendResult;
  if (!ImGui_ImplVulkan_Init(&info, renderPass_.get())) {
    ImGui_ImplGlfw_Shutdown();
    throw std::runtime_error("Dear ImGui: the Vulkan backend did not start");
  }
  backendsReady_ = true;
  context.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

ImGuiLayer::~ImGuiLayer() {
  if (backendsReady_) {
    context_.vk().DeviceWaitIdle(context_.device());  // the last frames may still draw with the backend's buffers
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  }
  ImGui::DestroyContext(imgui_);
}

void ImGuiLayer::newFrame(const std::function<void(ImGuiIO&)>& feed) {
  ImGui::SetCurrentContext(imgui_);
  if (frameOpen_) ImGui::EndFrame();
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (feed) feed(ImGui::GetIO());
  ImGui::NewFrame();
  frameOpen_ = true;
}

bool ImGuiLayer::capturesMouse() const { return imgui_ && ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::capturesKeyboard() const { return imgui_ && ImGui::GetIO().WantCaptureKeyboard; }

ImageHandle ImGuiLayer::addPass(RenderGraph& graph, ImageHandle output) {
  ImGui::SetCurrentContext(imgui_);
  ImGui::Render();
  frameOpen_ = false;
  struct Data {
    ImageHandle output;
  };
  return graph.addPass<Data>(
                  "imgui",
                  [&](PassBuilder& b, Data& d) { d.output = b.write(output, Access::ColorAttachmentByPass); },
                  [this](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
                    const VkExtent3D extent = r.imageDesc(d.output).extent;
                    record(cmd, r.view(d.output), {extent.width, extent.height});
                  })
      .output;
}

void ImGuiLayer::record(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent) {
  // The host waited for the frame `framesInFlight` back before recording this one: its framebuffer is free.
  while (framebuffers_.size() >= framesInFlight_ + 1) framebuffers_.pop_front();
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = renderPass_.get();
  info.attachmentCount = 1;
  info.pAttachments = &view;
  info.width = extent.width;
  info.height = extent.height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VK_CHECK(context_.vk().CreateFramebuffer(context_.device(), &info, context_.allocator(), &framebuffer));
  framebuffers_.emplace_back(context_.device(), framebuffer, context_.vk().DestroyFramebuffer, context_.allocator());

  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = renderPass_.get();
  begin.framebuffer = framebuffer;
  begin.renderArea = {{0, 0}, extent};
  context_.vk().CmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  context_.vk().CmdEndRenderPass(cmd);
}

}  // namespace engine
