#include "modules/clouds/render/cloud_schedule.h"

#include <algorithm>
#include <cmath>

#include "modules/clouds/light/light_orders.h"
#include "modules/clouds/light/light_volume.h"

namespace clouds {

bool boxInView(const glm::mat4& viewProjection, const glm::dvec3& eye, const glm::dvec3& boxMin,
               const glm::dvec3& boxSize, double maxDistance) {
  const glm::dvec3 nearest = glm::clamp(eye, boxMin, boxMin + boxSize);
  if (glm::length(nearest - eye) > maxDistance) return false;
  // Outside when all eight corners are beyond the same plane: behind the eye (w <= 0) or past a side (|x|, |y| > w).
  int behind = 0, left = 0, right = 0, below = 0, above = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p = boxMin + boxSize * glm::dvec3(corner & 1, (corner >> 1) & 1, corner >> 2);
    const glm::dvec4 clip = glm::dmat4(viewProjection) * glm::dvec4(p, 1.0);
    behind += clip.w <= 0.0;
    left += clip.x < -clip.w;
    right += clip.x > clip.w;
    below += clip.y < -clip.w;
    above += clip.y > clip.w;
  }
  return behind < 8 && left < 8 && right < 8 && below < 8 && above < 8;
}

double levelOfDetail(double cellSize, double distance, double focal, uint32_t height, double pixelsPerCell, double minimum) {
  if (pixelsPerCell <= 0.0 || distance <= 0.0) return 1.0;
  const double pixels = cellSize / distance * focal * 0.5 * height;
  return std::clamp(pixels / pixelsPerCell, minimum, 1.0);
}

double WorkCost::caStep(const GridSize& grid) {
  // The step, the smoothing and the support pass each dispatch once; the pair upload is a copy.
  return of(grid.voxels(), 4);
}

double WorkCost::lightUpdate(const GridSize& light, bool visibility, LightSweepMethod method, uint32_t orderIterations,
                             double densityCost) {
  // The rays: one dispatch, about 25 ns a light cell (cloud_bench --light: 0.9 ms at 32^3, 6 ms at 64^3, 47-62 ms at
  // 128^3), mostly the density's samples; the rays outside the box that a tile carries along are in that figure.
  // The visibility: three dispatches, about 10 ns a cell (0.4 ms at 32^3, 22 ms at 128^3). What a small cloud's
  // update costs beyond its cells, in a frame: 0.15 ms for the rays and 0.16 for the visibility (cloud_bench --field,
  // 2026-12-24: a wall of 64 clouds of 8^3 light cells, 8.8 updates a frame, 1.39 and 1.44 ms a frame): more than a
  // dispatch's 60 us, each being a render-graph pass of its own with its barriers.
  // The per-slice sweep: as many slices as the longest edge at most, a dispatch each.
  const auto cells = static_cast<double>(light.voxels());
  const double slices = method == LightSweepMethod::PerSlice ? of(0, std::max({light.x, light.y, light.z})) : 0.0;
  // The orders: ordersIterationMs an iteration, and a render-graph pass.
  const double orders = orderIterations > 0 ? orderIterations * ordersIterationMs(light) + 0.1 : 0.0;
  return slices + orders + (visibility ? cells * 35e-6 * densityCost + 0.31 : cells * 25e-6 * densityCost + 0.15);
}

double lightDensityCost(const GridSize& density, const GridSize& light) {
  const double beyondCaches = std::cbrt(static_cast<double>(density.voxels()) / (128.0 * 128.0 * 128.0));
  return lightStepSamples(density, light) * std::max(1.0, beyondCaches);
}

uint32_t lightUpdateFramesFor(unsigned frames, const GridSize& light, bool visibility, double budgetMs, LightSweepMethod method,
                              uint32_t orderIterations, double densityCost) {
  if (method == LightSweepMethod::PerSlice) return 1;  // its slices cannot be recorded in ranges
  if (frames != 0) return frames;
  if (budgetMs <= 0.0) return 1;
  const double cost = WorkCost::lightUpdate(light, visibility, LightSweepMethod::Rays, orderIterations, densityCost);
  // An update of half the budget or more is at least three frames' work: whole, it is its frame's spike.
  const double least = cost >= 0.5 * budgetMs ? 3.0 : 1.0;
  return static_cast<uint32_t>(std::clamp(std::max(std::ceil(cost / budgetMs), least), 1.0, 16.0));
}

LightPassCosts lightPassEstimates(const GridSize& light, bool visibility, uint32_t orderIterations, double densityCost) {
  const double rays = WorkCost::lightUpdate(light, false, LightSweepMethod::Rays, 0, densityCost);
  const double visibilityMs =
      visibility ? WorkCost::lightUpdate(light, true, LightSweepMethod::Rays, 0, densityCost) - rays : 0.0;
  return {rays, visibilityMs / LightVisibilityKernel::kPasses,
          orderIterations > 0 ? ordersIterationMs(light) / LightOrdersKernel::kPassesPerIteration : 0.0};
}

std::vector<WorkGrant> grantWork(std::span<const WorkDemand> demands, double budgetMs) {
  struct Item {
    std::size_t cloud;
    bool light;
    double priority;
  };
  std::vector<Item> items;
  for (std::size_t i = 0; i < demands.size(); ++i) {
    if (demands[i].steps > 0) items.push_back({i, false, demands[i].priority});
    if (demands[i].light) items.push_back({i, true, demands[i].lightPriority});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.priority > b.priority; });
  const bool unlimited = budgetMs <= 0.0;
  std::vector<WorkGrant> grants(demands.size());
  double spent = 0.0;
  uint32_t shares = 0, granted = 0;  // spread updates' shares charged; items granted
  // A spread update under way takes its share first: the rest of the budget is what is left.
  for (const WorkDemand& d : demands)
    if (d.lightContinuing) {
      spent += d.lightMs;
      ++shares;
    }
  for (const Item& item : items) {
    const WorkDemand& d = demands[item.cloud];
    WorkGrant& g = grants[item.cloud];
    const bool served = shares + granted > 0;  // some work runs: from now on only what fits
    if (item.light) {
      g.light = d.lightRequired || unlimited || spent + d.lightMs <= budgetMs || !served;
      if (g.light) spent += d.lightMs;
      granted += g.light;
    } else {
      auto fitting = [&] {
        const double fit = std::floor((budgetMs - spent) / std::max(d.stepMs, 1e-9));
        return unlimited ? d.steps : static_cast<uint32_t>(std::clamp(fit, 0.0, static_cast<double>(d.steps)));
      };
      g.steps = fitting();
      // A cloud's own share does not stand in the way of its steps: it waits a frame. Taking it first whatever the
      // steps, a 256^3 cloud's light (16 frames an update, one after another) had let its CA step once in 17 frames.
      if (g.steps == 0 && d.lightContinuing) {
        spent -= d.lightMs;
        --shares;
        g.steps = fitting();
        if (g.steps == 0 && shares + granted == 0) g.steps = 1;
        g.lightPaused = g.steps > 0;
        if (!g.lightPaused) {
          spent += d.lightMs;
          ++shares;
        }
      }
      if (g.steps == 0 && !served) g.steps = 1;
      spent += g.steps * d.stepMs;
      granted += g.steps > 0;
    }
  }
  // The part of a step run ahead (half a step, roughly) is not an item: it runs whatever the budget, and a share of
  // its cloud's light that does not fit beside it waits.
  for (std::size_t i = 0; i < demands.size(); ++i) {
    const WorkDemand& d = demands[i];
    if (unlimited || !d.lightContinuing || !d.stepAhead || grants[i].lightPaused || spent + 0.5 * d.stepMs <= budgetMs) continue;
    grants[i].lightPaused = true;
    spent -= d.lightMs;
  }
  return grants;
}

}  // namespace clouds
