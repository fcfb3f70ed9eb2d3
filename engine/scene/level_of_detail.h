#pragma once
// Discrete levels of detail as glTF's MSFT_lod extension states them: a node
// lists coarser nodes, and MSFT_screencoverage gives, per level, the least
// share of the screen the object must cover for that level to be drawn.
// Header-only so the tool that writes the demo terrain uses the same measure.
#include <cmath>
#include <numbers>
#include <span>

#include <glm/glm.hpp>

namespace engine {

// A coverage threshold no object reaches (coverage is at most 1): the level is never drawn.
inline constexpr float kNeverCovered = 2.0f;

// The share of the viewport's area covered by a sphere of `radius` at
// `distance` from the eye (1 when the eye is inside it), for a perspective
// projection with cot(fovY / 2) = `cotHalfFovY` and width / height = `aspect`.
inline float screenCoverage(float radius, float distance, float cotHalfFovY, float aspect) {
  if (distance <= radius) return 1.0f;
  // tan of the sphere's angular radius, in units of the viewport's half height.
  const float r = radius / std::sqrt(distance * distance - radius * radius) * cotHalfFovY;
  return std::fmin(1.0f, std::numbers::pi_v<float> * r * r / (4.0f * aspect));
}

// The radius of the sphere around a box that screenCoverage measures.
inline float boundingRadius(const glm::vec3& boxMin, const glm::vec3& boxMax) { return glm::length(boxMax - boxMin) * 0.5f; }

// The level to draw: the first whose threshold `coverage` reaches; -1 below
// the last threshold (MSFT_lod draws nothing there; a last threshold of 0
// keeps the coarsest level at any distance).
inline int selectLevel(std::span<const float> thresholds, float coverage) {
  for (std::size_t level = 0; level < thresholds.size(); ++level)
    if (coverage >= thresholds[level]) return static_cast<int>(level);
  return -1;
}

}  // namespace engine
