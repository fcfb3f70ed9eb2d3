#pragma once
// Mouse and keyboard camera for the window: drag with the left button to
// look, W/A/S/D to move, Q/E down/up, Shift for 5x speed.
#include "engine/scene/camera.h"

namespace engine {

class Window;

class FlyCamera {
 public:
  explicit FlyCamera(float metresPerSecond = 150.0f) : speed_(metresPerSecond) {}
  void update(const Window& window, Camera& camera, float seconds);

 private:
  float speed_;
  bool dragging_ = false;
  double lastX_ = 0.0, lastY_ = 0.0;
};

}  // namespace engine
