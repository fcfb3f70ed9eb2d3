#pragma once
// Inter-cloud shadows: which clouds lie between a cloud and the sun, and the
// sun-space map their shadow is drawn into for that cloud's light sweep (read
// where light enters the box: CloudLight::Sunlit). A cloud's light then holds
// the shadow of every cloud above it, so a map of several clouds takes the
// lowest cloud's light at each texel (a minimum, not a product: the clouds
// above it are already in its light).
#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "modules/clouds/render/cloud_shadow_map.h"

namespace clouds {

struct SunBox {
  glm::dvec3 min{0.0}, size{0.0};
  glm::dvec3 center() const { return min + 0.5 * size; }
};

// Whether `caster` shadows part of `receiver`: the boxes are apart (boxes that
// interpenetrate do not shadow each other's light) and some ray towards the
// sun meets the receiver and then the caster (exact; for boxes apart, every
// ray that meets both then meets them in that order).
bool castsShadowOn(const SunBox& caster, const SunBox& receiver, const glm::dvec3& sun);

// For each box, the indices of the boxes that shadow it, nearest the box
// first, at most `limit`. Boxes are binned across the sun, so a field of a
// thousand clouds costs a few candidates a box, not a thousand.
std::vector<std::vector<std::size_t>> occludersOf(std::span<const SunBox> boxes, const glm::dvec3& sun, std::size_t limit);

// An order of the first `count` boxes (the clouds to light) in which each
// comes after those among them that shadow it (`occluders`, as occludersOf
// gives), the one nearest the sun first wherever the order is free. Boxes
// long enough can shadow one another in a cycle; it is broken at its box
// nearest the sun.
std::vector<std::size_t> lightingOrder(std::span<const SunBox> boxes, std::size_t count,
                                       const std::vector<std::vector<std::size_t>>& occluders, const glm::dvec3& sun);

// The sunlit map for `receiver`: its whole shadow across the sun with two
// texels to spare each side, about `texelMetres` a texel (8 to 256 texels a side).
ShadowMapFrame sunlitFrame(const SunBox& receiver, const glm::dvec3& sun, double texelMetres);

}  // namespace clouds
