#include "engine/platform/fly_camera.h"

#include <GLFW/glfw3.h>

#include <algorithm>

#include "engine/platform/window.h"

namespace engine {

void FlyCamera::update(const Window& window, Camera& camera, float seconds) {
  constexpr float kDegreesPerPixel = 0.15f;
  double x = 0.0, y = 0.0;
  window.cursorPosition(x, y);
  if (window.mouseButtonDown(GLFW_MOUSE_BUTTON_LEFT)) {
    if (dragging_) {
      camera.yawDegrees += static_cast<float>(x - lastX_) * kDegreesPerPixel;
      camera.pitchDegrees = std::clamp(camera.pitchDegrees - static_cast<float>(y - lastY_) * kDegreesPerPixel, -89.0f, 89.0f);
    }
    dragging_ = true;
  } else {
    dragging_ = false;
  }
  lastX_ = x;
  lastY_ = y;

  glm::vec3 move(0.0f);
  if (window.keyDown(GLFW_KEY_W)) move += camera.forward();
  if (window.keyDown(GLFW_KEY_S)) move -= camera.forward();
  if (window.keyDown(GLFW_KEY_D)) move += camera.right();
  if (window.keyDown(GLFW_KEY_A)) move -= camera.right();
  if (window.keyDown(GLFW_KEY_E)) move.y += 1.0f;
  if (window.keyDown(GLFW_KEY_Q)) move.y -= 1.0f;
  const float boost = window.keyDown(GLFW_KEY_LEFT_SHIFT) ? 5.0f : 1.0f;
  if (glm::length(move) > 0.0f) camera.position += glm::normalize(move) * speed_ * boost * seconds;
}

}  // namespace engine
