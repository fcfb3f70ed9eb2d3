// A light update spread over frames (LightSettings::updateFrames): its work in units, the rays through a range
// of their steps (slices) each, every workgroup in every range, each ray's light kept in a buffer from one range
// to the next, then each of the visibility's passes and the orders' (a pass much dearer than a frame's share in
// parts of its columns); a frame takes a range, or its share of the passes. Written into the image that is not the
// front, which becomes the front on the last frame. Each unit reads the density as its own frame has it, taken
// ahead to when the light will be shown (CloudLight::blendToLight; a step may land in between: the light then mixes
// two steps' densities for one update, as a light a step late would); the sun and the optics stay those the update
// started with. (Every n-th row of workgroups a unit had been tried first: on lavapipe's two threads a share of few
// heavy workgroups took far longer than its part, and a sweep with fewer than 8 rows was not split at all.)
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "modules/clouds/light/cloud_light.h"

namespace clouds {

double LightPassCosts::passesShare(uint32_t visibilityPasses, uint32_t ordersPasses) const {
  const double passes = passesMs(visibilityPasses, ordersPasses);
  return passes > 0.0 ? passes / (raysMs + passes) : 0.0;
}

uint32_t columnPartsFor(double passMs, double partMs, const GridSize& lightSize) {
  if (passMs <= 0.0 || partMs <= 0.0) return 1u;
  return std::clamp(static_cast<uint32_t>(std::lround(passMs / partMs)), 1u, columnRowGroups(lightSize));
}

ColumnParts ordersPartsFor(double ordersPassMs, double partMs, const GridSize& lightSize) {
  ColumnParts parts;
  for (uint32_t axis = 0; axis < 3; ++axis) parts.axis[axis] = columnPartsFor(ordersPassMs * kOrdersPassWeights[axis], partMs, lightSize);
  return parts;
}

uint32_t passFramesOf(uint32_t frames, const LightPassCosts& costs, uint32_t visibilityPasses, uint32_t ordersPasses,
                      const GridSize& lightSize) {
  // Their share of the estimated cost (the escape model's visibility about 0.3 of its update; an orders iteration of
  // a 128^3 light more than its rays), at least one frame and one left for the rays, and no more than their parts can
  // fill: a pass may go in as many parts as the light has workgroup rows. (Held to a frame a pass, a 128^3 light's six
  // passes had taken 6 of its 16 frames where their cost asked for 10: the update's slowest frames.)
  const uint32_t passes = visibilityPasses + ordersPasses;
  if (passes == 0) return 0;
  const auto share = static_cast<uint32_t>(std::lround(frames * costs.passesShare(visibilityPasses, ordersPasses)));
  return std::clamp(share, 1u, std::max(1u, std::min(frames - 1, passes * columnRowGroups(lightSize))));
}

CloudLight::Staged CloudLight::plannedStages(const LightSweepParams& params, const Inputs& inputs, uint32_t iterations) {
  const uint32_t frames = settings_.updateFrames;
  const bool escape = inputs.scattering.multiple.escapes();
  const uint32_t visibility = escape ? LightVisibilityKernel::kPasses : 0;
  const uint32_t passes = visibility + iterations * LightOrdersKernel::kPassesPerIteration;
  const LightPassCosts& costs = settings_.costs;
  const uint32_t passFrames = passFramesOf(frames, costs, visibility, passes - visibility, size_);
  const uint32_t rayUnits = std::min(LightSweepKernel::raySteps(params), frames - passFrames);
  // Passes much dearer than a frame's share of them are recorded in parts of their columns, about a quarter of that
  // share each (never under 0.5 ms: a dispatch's fixed cost is 0.06 ms), so that no frame carries a whole one: an
  // orders pass of a 128^3 light is about an eighth of the update. An orders iteration's passes differ in cost (the x
  // pass the cheapest, the z pass the dearest: kOrdersPassWeights) and take parts by it, so that each frame's units
  // cost about the same.
  const double partMs = passFrames > 0 ? std::max(0.5, costs.passesMs(visibility, passes - visibility) / passFrames / 4.0) : 0.0;
  Staged s{params};
  s.visibilityParts.axis.fill(columnPartsFor(costs.visibilityPassMs, partMs, size_));
  s.ordersParts = ordersPartsFor(costs.ordersPassMs, partMs, size_);
  s.rayUnits = rayUnits;
  s.visibilityUnits = rayUnits + (escape ? s.visibilityParts.units() : 0);
  s.units = s.visibilityUnits + iterations * s.ordersParts.units();
  s.framesLeft = s.frames = rayUnits + passFrames;
  if (iterations > 0) s.orders = ordersParams(inputs);
  return s;
}

CloudLight::Images CloudLight::addStage(engine::RenderGraph& graph, const Inputs& inputs, engine::ImageHandle front) {
  Staged& s = *staged_;
  const uint32_t back = 1 - front_;
  // This frame's share: a range of the rays' steps, or the passes left over its frames left. The escape model's
  // visibility passes round down (two frames: the x pass, the costliest, alone, then y and z); the orders' passes,
  // each about twice a visibility pass, come last, so there the frames before them take the extra units (six
  // passes over four frames: 2, 2, 1, 1, not 1, 1, 2, 2, whose last frames carried two orders passes each).
  const uint32_t left = s.units - s.done;
  const bool heavyLast = s.visibilityUnits < s.units;
  const uint32_t passes = heavyLast ? (left + s.framesLeft - 1) / s.framesLeft : std::max(1u, left / s.framesLeft);
  const uint32_t first = s.done, count = s.done < s.rayUnits ? 1 : passes;
  struct Stage {
    engine::ImageHandle density, light, sunlit, sky;
    engine::BufferHandle scratch, carry, orders;
  };
  const engine::ImageHandle image = importImage(graph, back);
  const bool visibility = first + count > s.rayUnits;  // this frame records some of the visibility's or orders' passes
  const engine::BufferHandle scratch = visibility ? importScratch(graph) : engine::BufferHandle{};
  const bool orders = first + count > s.visibilityUnits;
  const engine::BufferHandle ordersBuffer = orders ? importOrders(graph) : engine::BufferHandle{};
  const engine::ImageHandle sky = orders ? importSky(graph, back) : engine::ImageHandle{};
  const bool rays = first < s.rayUnits;
  const engine::BufferHandle carry =
      rays ? graph.importBuffer(name_ + " light rays carried", engine::importOf(*carry_, carryTracking_)) : engine::BufferHandle{};
  const Stage& written = graph.addPass<Stage>(
      name_ + " light sweep",  // the kind hosts see in lastFrameTimes, the visibility's passes included
      [&](engine::PassBuilder& b, Stage& d) {
        d.density = b.read(inputs.densityPairs, engine::Access::ComputeSampled);
        d.light = b.write(image, engine::Access::ComputeStorageReadWrite);  // later units read what earlier ones wrote
        if (inputs.sunlit) d.sunlit = b.read(inputs.sunlit->map, engine::Access::ComputeSampled);
        if (visibility) d.scratch = b.write(scratch, engine::Access::ComputeSampledStorageWrite);
        if (rays) d.carry = b.write(carry, engine::Access::ComputeStorageReadWrite);
        if (orders) {
          d.orders = b.write(ordersBuffer, engine::Access::ComputeSampledStorageReadWrite);
          d.sky = b.write(sky, engine::Access::ComputeStorageReadWrite);  // a frame of x or y passes keeps it
        }
      },
      [this, first, count, params = s.params, rayUnits = s.rayUnits, visibilityUnits = s.visibilityUnits, ordersParams = s.orders,
       blend = blendToLight(inputs, s.frames), shadowed = inputs.sunlit.has_value(), visibilityParts = s.visibilityParts,
       ordersParts = s.ordersParts](const engine::PassResources& r, const Stage& d, VkCommandBuffer cmd) {
        const uint32_t steps = LightSweepKernel::raySteps(params);
        for (uint32_t unit = first; unit < first + count; ++unit) {
          if (unit > first) engine::computeToComputeBarrier(context_.vk(), cmd);
          if (unit < rayUnits) {
            LightSweepParams p = params;
            p.densityBlend = blend;
            p.steps = {unit * steps / rayUnits, (unit + 1) * steps / rayUnits};
            if (shadowed) p.sunlitMap = r.view(d.sunlit);
            kernel_.record(cmd, r.view(d.density), {.image = r.view(d.light), .carry = r.buffer(d.carry)}, p);
          } else if (unit < visibilityUnits) {
            kernel_.visibility().record(cmd, r.view(d.density), r.view(d.light), *scratch_, size_, params.boxSize,
                                        params.scattering.extinction, blend, params.orientation, unit - rayUnits, 1, visibilityParts);
          } else {
            kernel_.orders().record(cmd, r.view(d.light), r.view(d.sky), *scratch_, *orders_, ordersParams, unit - visibilityUnits, 1,
                                    ordersParts);
          }
        }
      });
  s.done += count;
  --s.framesLeft;
  if (s.done < s.units) return sampled(graph, front);  // the march goes on with the last complete light
  front_ = back;
  staged_.reset();
  ++sweeps_;
  return {written.light, orders ? written.sky : written.light};  // the orders' last pass is the update's last unit
}

}  // namespace clouds
