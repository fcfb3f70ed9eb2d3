#pragma once
// Clouds turned about the vertical by quarter turns or mirrored, so that
// instances of one simulation look different: the CPU side of
// shared::densityCoordinates (cloud_render_interface.h). The box stays
// axis-aligned in the world; its cells along the world's axes are the
// density's with x and z swapped by an odd number of turns, and the light
// volume is laid out along the world's axes like the box.
#include <cstdint>

#include <glm/glm.hpp>

#include "modules/clouds/sim/grid.h"

namespace clouds {

// Orientation codes: quarter turns (0-3) plus 4 when mirrored.
inline constexpr uint32_t kOrientations = 8;

// The density's cells along the world's axes.
GridSize orientedGrid(const GridSize& density, uint32_t orientation);

// Where world-box coordinates uvw ([0, 1]^3) fall in the density's, and back (exact: the map permutes and flips axes).
glm::dvec3 densityCoordinates(const glm::dvec3& uvw, uint32_t orientation);
glm::dvec3 worldCoordinates(const glm::dvec3& densityUvw, uint32_t orientation);

}  // namespace clouds
