#include "modules/clouds/render/cloud_occluders.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace clouds {
namespace {

// The widest the box's shadow is across the sun: the longest of its diagonals seen along the sun.
double shadowDiameter(const glm::dvec3& size, const glm::dvec3& sun) {
  double widest = 0.0;
  for (int signs = 0; signs < 4; ++signs) {
    const glm::dvec3 diagonal = size * glm::dvec3(1.0, signs & 1 ? -1.0 : 1.0, signs & 2 ? -1.0 : 1.0);
    widest = std::max(widest, glm::length(diagonal - glm::dot(diagonal, sun) * sun));
  }
  return widest;
}

}  // namespace

bool castsShadowOn(const SunBox& caster, const SunBox& receiver, const glm::dvec3& sun) {
  bool apart = false;
  for (int axis = 0; axis < 3; ++axis)
    apart = apart || caster.min[axis] >= receiver.min[axis] + receiver.size[axis] ||
            caster.min[axis] + caster.size[axis] <= receiver.min[axis];
  if (!apart) return false;
  // A ray towards the sun meets the receiver at p and then the caster at p + t sun (t > 0) exactly when
  // t sun lies in the box of differences caster - receiver: a ray from the origin against that box.
  const glm::dvec3 lo = caster.min - (receiver.min + receiver.size), hi = caster.min + caster.size - receiver.min;
  double near = 0.0, far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (sun[axis] == 0.0) {
      if (lo[axis] >= 0.0 || hi[axis] <= 0.0) return false;  // the rays never move along this axis
      continue;
    }
    const double t0 = lo[axis] / sun[axis], t1 = hi[axis] / sun[axis];
    near = std::max(near, std::min(t0, t1));
    far = std::min(far, std::max(t0, t1));
  }
  return far > near;
}

std::vector<std::vector<std::size_t>> occludersOf(std::span<const SunBox> boxes, const glm::dvec3& sun, std::size_t limit) {
  const auto [u, v] = sunPlaneAxes(sun);
  // Bins across the sun as wide as the widest shadow: boxes whose shadows overlap sit in neighbouring bins.
  double bin = 1e-6;
  for (const SunBox& box : boxes) bin = std::max(bin, shadowDiameter(box.size, sun));
  auto binOf = [&](const SunBox& box) {
    const glm::dvec3 c = box.center();
    return glm::i64vec2(std::floor(glm::dot(c, u) / bin), std::floor(glm::dot(c, v) / bin));
  };
  auto key = [](glm::i64vec2 b) { return (static_cast<uint64_t>(b.x) << 32) ^ static_cast<uint32_t>(b.y); };
  std::unordered_map<uint64_t, std::vector<std::size_t>> bins;
  for (std::size_t i = 0; i < boxes.size(); ++i) bins[key(binOf(boxes[i]))].push_back(i);

  std::vector<std::vector<std::size_t>> occluders(boxes.size());
  for (std::size_t r = 0; r < boxes.size(); ++r) {
    const glm::i64vec2 home = binOf(boxes[r]);
    std::vector<std::size_t>& found = occluders[r];
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dx = -1; dx <= 1; ++dx) {
        const auto candidates = bins.find(key(home + glm::i64vec2(dx, dy)));
        if (candidates == bins.end()) continue;
        for (std::size_t c : candidates->second)
          if (c != r && castsShadowOn(boxes[c], boxes[r], sun)) found.push_back(c);
      }
    const glm::dvec3 centre = boxes[r].center();
    auto height = [&](std::size_t c) { return glm::dot(boxes[c].center() - centre, sun); };
    std::sort(found.begin(), found.end(), [&](std::size_t a, std::size_t b) { return height(a) < height(b); });
    if (found.size() > limit) found.resize(limit);
  }
  return occluders;
}

std::vector<std::size_t> lightingOrder(std::span<const SunBox> boxes, std::size_t count,
                                       const std::vector<std::vector<std::size_t>>& occluders, const glm::dvec3& sun) {
  auto height = [&](std::size_t i) { return glm::dot(boxes[i].center(), sun); };
  std::vector<uint32_t> waitingFor(count, 0);  // occluders among the first `count` not yet ordered
  std::vector<std::vector<std::size_t>> shadows(count);  // whom each shadows
  for (std::size_t r = 0; r < count; ++r)
    for (std::size_t c : occluders[r])
      if (c < count) {
        ++waitingFor[r];
        shadows[c].push_back(r);
      }
  auto lower = [&](std::size_t a, std::size_t b) { return height(a) < height(b); };
  std::vector<std::size_t> ready, order;  // ready: a heap, nearest the sun on top
  std::vector<bool> placed(count, false);
  for (std::size_t i = 0; i < count; ++i)
    if (waitingFor[i] == 0) ready.push_back(i);
  std::make_heap(ready.begin(), ready.end(), lower);
  while (order.size() < count) {
    if (ready.empty()) {  // a cycle: start it at its box nearest the sun
      std::size_t next = count;
      for (std::size_t i = 0; i < count; ++i)
        if (!placed[i] && (next == count || height(i) > height(next))) next = i;
      ready.push_back(next);
    }
    std::pop_heap(ready.begin(), ready.end(), lower);
    const std::size_t i = ready.back();
    ready.pop_back();
    if (placed[i]) continue;
    placed[i] = true;
    order.push_back(i);
    for (std::size_t r : shadows[i])
      if (!placed[r] && --waitingFor[r] == 0) {
        ready.push_back(r);
        std::push_heap(ready.begin(), ready.end(), lower);
      }
  }
  return order;
}

ShadowMapFrame sunlitFrame(const SunBox& receiver, const glm::dvec3& sun, double texelMetres) {
  // Two texels to spare each side: the sweep reads up to half a light cell (a texel at the callers' scale) beyond
  // the box, and the frame's centre snaps to whole texels.
  const double side = shadowDiameter(receiver.size, sun) + 4.0 * texelMetres;
  const auto texels = static_cast<uint32_t>(std::clamp(std::ceil(side / texelMetres), 8.0, 256.0));
  return shadowMapFrame(receiver.center(), sun, side, texels);
}

}  // namespace clouds
