#include "engine/platform/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <stdexcept>

#include "engine/gpu/vk_check.h"

namespace engine {
namespace {

std::string glfwErrorText() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  return description ? std::string(description) + " (GLFW error " + std::to_string(code) + ")" : "unknown GLFW error";
}

void initGlfw() {
  if (!glfwInit()) throw std::runtime_error("cannot open a window: " + glfwErrorText());
  if (!glfwVulkanSupported()) throw std::runtime_error("GLFW found no Vulkan loader for window surfaces");
}

}  // namespace

Window::Window(const std::string& title, uint32_t width, uint32_t height) {
  initGlfw();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(static_cast<int>(width), static_cast<int>(height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string error = glfwErrorText();
    glfwTerminate();
    throw std::runtime_error("cannot create a window: " + error);
  }
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> Window::requiredInstanceExtensions() {
  initGlfw();
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw std::runtime_error("GLFW cannot present with Vulkan here: " + glfwErrorText());
  return {names, names + count};
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::pollEvents() const { glfwPollEvents(); }
void Window::waitEvents() const { glfwWaitEventsTimeout(0.1); }

VkExtent2D Window::framebufferSize() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {static_cast<uint32_t>(width), static_cast<uint32_t>(height)};
}

bool Window::keyDown(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool Window::mouseButtonDown(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }
void Window::cursorPosition(double& x, double& y) const { glfwGetCursorPos(window_, &x, &y); }

}  // namespace engine
