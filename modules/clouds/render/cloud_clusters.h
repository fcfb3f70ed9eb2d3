#pragma once
// The order the ray march composites clouds in. Boxes that do not meet are
// drawn one over another, farthest first; boxes that interpenetrate (or a
// chain of them) form a cluster drawn in one march, sample by sample
// (cloud_march_cluster.frag.glsl), since no order of whole boxes is right
// for them. A cluster of more than `maxPerUnit` boxes is split by distance
// into units of at most that many (each exact inside, ordered between).
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace clouds {

struct CompositeBox {
  glm::dvec3 min{0.0};
  glm::dvec3 size{0.0};
};

// Units of box indices, farthest from `eye` first; within a unit, farthest first.
std::vector<std::vector<std::size_t>> compositeUnits(const std::vector<CompositeBox>& boxes, const glm::dvec3& eye,
                                                     std::size_t maxPerUnit);

}  // namespace clouds
