// A light update spread over frames (LightSettings::updateFrames): its work in units, every n-th row of ray
// tiles one unit (rows u, u + n, ...: a contiguous range of rows held the box's full middle or its empty edge,
// and on lavapipe's two threads a share of few heavy workgroups took far longer than its part) and each of the
// visibility's passes another, a frame taking an even share of what is left;
// written into the image that is not the front, which becomes the front on the last frame. Each unit reads the
// density as its own frame has it (a step may land in between: the light then mixes two steps' densities for
// one update, as a light a step late would); the sun and the optics stay those the update started with.
#include <algorithm>
#include <string>

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "modules/clouds/light/cloud_light.h"

namespace clouds {

engine::ImageHandle CloudLight::addStage(engine::RenderGraph& graph, const Inputs& inputs, engine::ImageHandle front) {
  Staged& s = *staged_;
  const uint32_t back = 1 - front_;
  const uint32_t first = s.done, count = (s.units - s.done + s.framesLeft - 1) / s.framesLeft;  // this frame's share
  struct Stage {
    engine::ImageHandle density, light, sunlit;
    engine::BufferHandle scratch;
  };
  const engine::ImageHandle image = importImage(graph, back);
  const bool visibility = first + count > s.rayUnits;  // this frame records some of the visibility's passes
  const engine::BufferHandle scratch = visibility ? importScratch(graph) : engine::BufferHandle{};
  const engine::ImageHandle written = graph.addPass<Stage>(
      name_ + " light sweep",  // the kind hosts see in lastFrameTimes, the visibility's passes included
      [&](engine::PassBuilder& b, Stage& d) {
        d.density = b.read(inputs.densityPairs, engine::Access::ComputeSampled);
        d.light = b.write(image, engine::Access::ComputeStorageReadWrite);  // later units read what earlier ones wrote
        if (inputs.sunlit) d.sunlit = b.read(inputs.sunlit->map, engine::Access::ComputeSampled);
        if (visibility) d.scratch = b.write(scratch, engine::Access::ComputeSampledStorageWrite);
      },
      [this, first, count, params = s.params, rayUnits = s.rayUnits, blend = inputs.densityBlend,
       shadowed = inputs.sunlit.has_value()](const engine::PassResources& r, const Stage& d, VkCommandBuffer cmd) {
        for (uint32_t unit = first; unit < first + count; ++unit) {
          if (unit > first) engine::computeToComputeBarrier(context_.vk(), cmd);
          if (unit < rayUnits) {
            LightSweepParams p = params;
            p.densityBlend = blend;
            p.tileRows = {unit, rayUnits};  // every rayUnits-th row: each unit a like mix of full and empty rows
            if (shadowed) p.sunlitMap = r.view(d.sunlit);
            kernel_.record(cmd, r.view(d.density), {.image = r.view(d.light)}, p);
          } else {
            kernel_.visibility().record(cmd, r.view(d.density), r.view(d.light), *scratch_, size_, params.boxSize,
                                        params.scattering.extinction, blend, params.orientation, unit - rayUnits, 1);
          }
        }
      }).light;
  s.done += count;
  --s.framesLeft;
  if (s.done < s.units) return front;  // the march goes on with the last complete light
  front_ = back;
  staged_.reset();
  ++sweeps_;
  return written;
}

}  // namespace clouds
