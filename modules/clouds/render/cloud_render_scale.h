#pragma once
// The clouds' render scale frame by frame (CloudQuality::renderScale and
// fullResolutionPixels). Half resolution loses most where the clouds are small
// on screen, their cells a pixel or two across, and that is where marching
// every pixel costs little: with a pixel budget, clouds whose screen rectangle
// holds at most that many pixels are marched at full resolution. Each switch
// restarts the temporal history (a frame that marches every pixel), so the
// scale goes back to full only once the rectangle holds half the budget or
// less: a view that hovers about the budget does not switch to and fro.
#include <cstdint>
#include <optional>

#include "modules/clouds/render/cloud_quality.h"

namespace clouds {

class RenderScaleChoice {
 public:
  // This frame's render scale (1 or 0.5) for clouds that cover a rectangle of `coveredPixels` on screen.
  double thisFrame(const CloudQuality& quality, uint64_t coveredPixels);

 private:
  std::optional<bool> full_;  // the last frame's choice under a budget; none before the first
};

}  // namespace clouds
