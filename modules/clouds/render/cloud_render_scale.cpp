#include "modules/clouds/render/cloud_render_scale.h"

namespace clouds {

double RenderScaleChoice::thisFrame(const CloudQuality& quality, uint64_t coveredPixels) {
  if (quality.renderScale >= 1.0 || quality.fullResolutionPixels <= 0.0) {
    full_.reset();
    return quality.renderScale;
  }
  const auto covered = static_cast<double>(coveredPixels);
  const double budget = quality.fullResolutionPixels;
  const bool wasFull = full_.value_or(covered <= budget);  // the first frame decides by the budget alone
  full_ = covered <= (wasFull ? budget : 0.5 * budget);
  return *full_ ? 1.0 : quality.renderScale;
}

}  // namespace clouds
