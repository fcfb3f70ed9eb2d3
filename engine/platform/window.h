#pragma once
// A GLFW window for Vulkan (no client API), with the input the fly camera
// reads. Throws std::runtime_error when no display can be opened.
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

struct GLFWwindow;

namespace engine {

class Window {
 public:
  Window(const std::string& title, uint32_t width, uint32_t height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  static std::vector<std::string> requiredInstanceExtensions();
  VkSurfaceKHR createSurface(VkInstance instance) const;

  bool shouldClose() const;
  void requestClose();
  void pollEvents() const;
  void waitEvents() const;  // blocks until something happens (e.g. while minimised)
  VkExtent2D framebufferSize() const;

  bool keyDown(int glfwKey) const;
  bool mouseButtonDown(int glfwButton) const;
  void cursorPosition(double& x, double& y) const;
  GLFWwindow* handle() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace engine
