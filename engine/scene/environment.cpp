#include "engine/scene/environment.h"

#include "engine/scene/camera.h"

namespace engine {

glm::vec3 Environment::sunDirection() const { return directionFromAngles(sunAzimuthDegrees, sunElevationDegrees); }

}  // namespace engine
