#pragma once
// What the view needs of each cloud this frame, and how much of its due work
// runs. A cloud outside the frustum or beyond the quality's distance records
// nothing (no march, no light, no CA step: its simulation pauses and, back in
// view, catches up at most CloudQuality::catchUpSteps). The CA steps and
// light updates of the clouds in view share a per-frame budget, handed out
// nearest and largest on screen first; what does not fit waits for a later
// frame, and waiting raises a cloud's priority so none starves.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "modules/clouds/light/cloud_light.h"
#include "modules/clouds/light/light_volume.h"
#include "modules/clouds/sim/grid.h"

namespace clouds {

// Whether any of the box may be seen: in front of the camera, inside the
// frustum's side planes (read from the clip coordinates' x, y and w, which
// every depth convention shares), and within `maxDistance` of the eye.
bool boxInView(const glm::mat4& viewProjection, const glm::dvec3& eye, const glm::dvec3& boxMin,
               const glm::dvec3& boxSize, double maxDistance);

// Level of detail: the share of the march's samples (and of the light's
// update rate) a cloud takes. Its cells, `cellSize` metres at `distance`,
// cover cellSize / distance * focal * height / 2 pixels through a projection
// of vertical scale `focal` (cot(fovY / 2)) on `height` lines; below
// `pixelsPerCell` the share falls in proportion, to `minimum` at least.
// 1 with pixelsPerCell 0 (off) or the camera inside the box (distance 0).
double levelOfDetail(double cellSize, double distance, double focal, uint32_t height, double pixelsPerCell, double minimum);

// The cost model the budget is spent in: estimated GPU milliseconds from the
// cells a pass touches and its dispatches (each with a barrier after it).
// Calibrated on lavapipe (docs/large_scenes.md): about 1 ns a cell for a CA
// step and its smoothing together, 60 us a dispatch; a light update 25 ns a
// light cell and 0.15 ms for the rays, 10 ns and 0.16 ms more for the visibility, and 15-29 ns and three dispatches
// an iteration of the orders model's orders (the sun's and the sky's).
struct WorkCost {
  static double of(uint64_t cells, uint32_t dispatches) { return static_cast<double>(cells) * 1e-6 + dispatches * 0.06; }
  static double caStep(const GridSize& grid);      // step, smoothing, support and upload
  // One update, with the escape model's visibility passes or without (the octaves model), and the orders
  // model's iterations of its orders; the per-slice sweep adds a dispatch a slice. The rays' and the visibility's
  // cells cost `densityCost` times as much where they sample a large density (lightDensityCost).
  static double lightUpdate(const GridSize& light, bool visibility, LightSweepMethod method = LightSweepMethod::Rays,
                            uint32_t orderIterations = 0, double densityCost = 1.0);
};

// What a light cell's density samples cost, against one sample from a grid that fits the caches: the samples a ray
// step takes (lightStepSamples), times the cube root of the density's cells over 128^3 beyond it. Measured on
// lavapipe (sky_scene, a 256^3 cloud's first light, 2026-12-25): the rays took 48 ns a cell of a 128^3 light (one
// sample) and 122 ns of a 64^3 light (two), the visibility 19 and 38 ns, against 25 and 10 ns from a 64^3 density.
double lightDensityCost(const GridSize& density, const GridSize& light);

// The frames a light update of `light` cells (with the visibility passes or without) is spread over for the
// setting `frames` (CloudQuality::lightUpdateFrames): itself, or for 0 as many as keep each frame's share of
// WorkCost::lightUpdate within `budgetMs`, and at least 3 for an update of half the budget or more (at most 16, the
// setting's own most; 1 with no budget). The per-slice sweep is whole: 1.
uint32_t lightUpdateFramesFor(unsigned frames, const GridSize& light, bool visibility, double budgetMs,
                              LightSweepMethod method = LightSweepMethod::Rays, uint32_t orderIterations = 0,
                              double densityCost = 1.0);
// What a spread update of `light` shares its frames out by (LightSettings::costs), from WorkCost: the rays', a
// visibility pass's (0 without visibility) and an orders pass's (0 without orders) estimated ms.
LightPassCosts lightPassEstimates(const GridSize& light, bool visibility, uint32_t orderIterations,
                                  double densityCost = 1.0);

// A cloud's due work as two items, steps and light, each with its priority
// (larger first: projected pixels, raised by the frames the item waited).
struct WorkDemand {
  double priority = 0.0;   // of the steps
  uint32_t steps = 0;      // CA steps due
  double stepMs = 0.0;     // each
  bool light = false;      // a light update is due
  bool lightRequired = false;  // the light was never computed: runs whatever the budget
  bool lightContinuing = false;  // a spread update under way (cloud_light.h): its share runs this frame, first
  bool stepAhead = false;        // no step due, but a step's CA pass or smoothing runs ahead (about half a step)
  double lightMs = 0.0;          // what an update (or a spread one's share) costs this frame
  double lightPriority = 0.0;
};

// The priority of a cloud's item: its size on screen, doubled, tripled, ...
// by the frames it waited, so every item is served within a bounded wait.
inline double workPriority(double projectedPixels, uint32_t framesWaited) {
  return (1.0 + projectedPixels) * (1.0 + framesWaited);
}

struct WorkGrant {
  uint32_t steps = 0;
  bool light = false;
  bool lightPaused = false;  // a spread update's share waits this frame: the cloud's own steps took the budget
};

// Grants items in priority order while `budgetMs` lasts (0: no limit). The
// first item served always runs (one step, or the light), so a cloud larger
// than the budget still moves; a light never computed always runs. A spread
// update under way takes its share before anything else, but gives way to
// its own cloud's steps (or the part of a step run ahead) where the two do not
// fit: the share then waits a frame.
std::vector<WorkGrant> grantWork(std::span<const WorkDemand> demands, double budgetMs);

}  // namespace clouds
