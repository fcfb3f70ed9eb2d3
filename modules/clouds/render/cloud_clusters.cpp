#include "modules/clouds/render/cloud_clusters.h"

#include <algorithm>
#include <numeric>

namespace clouds {
namespace {

// Interpenetrating: overlapping by more than a thousandth of the smaller box on every axis, so that boxes side by
// side (a wall of clouds, whose faces meet up to rounding) stay apart and keep their own, cheaper draws.
bool intersect(const CompositeBox& a, const CompositeBox& b) {
  const glm::dvec3 depth = glm::min(a.min + a.size, b.min + b.size) - glm::max(a.min, b.min);
  return glm::all(glm::greaterThan(depth, 1e-3 * glm::min(a.size, b.size)));
}

double distance(const CompositeBox& box, const glm::dvec3& eye) { return glm::length(box.min + 0.5 * box.size - eye); }

}  // namespace

std::vector<std::vector<std::size_t>> compositeUnits(const std::vector<CompositeBox>& boxes, const glm::dvec3& eye,
                                                     std::size_t maxPerUnit) {
  // Connected components of "interpenetrates" (union-find; scenes hold hundreds of boxes at most).
  std::vector<std::size_t> parent(boxes.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (intersect(boxes[i], boxes[j])) parent[root(i)] = root(j);

  std::vector<std::size_t> byDistance(boxes.size());
  std::iota(byDistance.begin(), byDistance.end(), std::size_t{0});
  std::stable_sort(byDistance.begin(), byDistance.end(),
                   [&](std::size_t a, std::size_t b) { return distance(boxes[a], eye) > distance(boxes[b], eye); });
  std::vector<std::vector<std::size_t>> components(boxes.size());
  for (std::size_t i : byDistance) components[root(i)].push_back(i);

  struct Unit {
    std::vector<std::size_t> members;
    double distance;  // the members' mean distance from the eye
  };
  std::vector<Unit> units;
  for (const std::vector<std::size_t>& component : components)
    for (std::size_t first = 0; first < component.size(); first += maxPerUnit) {
      Unit unit;
      unit.members.assign(component.begin() + static_cast<std::ptrdiff_t>(first),
                          component.begin() + static_cast<std::ptrdiff_t>(std::min(component.size(), first + maxPerUnit)));
      unit.distance = 0.0;
      for (std::size_t i : unit.members) unit.distance += distance(boxes[i], eye) / static_cast<double>(unit.members.size());
      units.push_back(std::move(unit));
    }
  std::stable_sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) { return a.distance > b.distance; });
  std::vector<std::vector<std::size_t>> order;
  for (Unit& unit : units) order.push_back(std::move(unit.members));
  return order;
}

}  // namespace clouds
