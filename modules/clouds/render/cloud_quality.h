#pragma once
// The speed/accuracy knobs of cloud rendering, and presets. Every knob is a
// sky_scene flag and a scene-file field; docs/clouds_rendering.md has their
// measured cost.
#include <string>

#include "modules/clouds/light/light_volume.h"

namespace clouds {

struct CloudQuality {
  double samplesPerVoxel = 1.0;       // raymarch samples per cell, along the axis whose cells a ray crosses fastest
  unsigned maxSteps = 1024;           // raymarch lattice steps per pixel and cloud at most (a safety cap)
  double lightScale = 0.5;            // light-volume resolution: 1, 1/2 or 1/4 of the density grid
  double lightUpdateInterval = 0.1;   // seconds between light updates while the density changes (0: every frame)
  unsigned densityRadius = 1;         // smoothing kernel radius of simulated clouds, cells
  double renderScale = 0.5;           // 1: full resolution; 0.5: half, with an edge-aware upsample
  // With renderScale 0.5, clouds whose screen rectangle holds at most this many pixels are marched at full
  // resolution (cloud_render_scale.h): where clouds are small on screen half resolution loses most of their
  // detail, and marching every pixel costs little. 0: renderScale alone.
  double fullResolutionPixels = 16384.0;
  bool jitter = true;                 // per-frame jittered ray start against banding
  // Temporal reprojection (cloud_temporal.h): 1 of every `temporal` pixels is
  // marched a frame, the rest reprojected from the last one: 1 (off), 4 or 16.
  unsigned temporal = 4;
  double transmittanceCutoff = 0.01;  // a ray stops when less than this shows through
  // Large scenes (cloud_schedule.h): what the view does not need does not run.
  double maxDistance = 100000.0;  // metres: a cloud farther from the camera is not drawn, lit or stepped
  double updateBudgetMs = 4.0;    // estimated GPU ms a frame for all clouds' CA steps and light updates; 0: no limit
  unsigned catchUpSteps = 8;      // missed CA steps a cloud runs at most when back in view or behind its budget
  // Level of detail by size on screen: a cloud whose cells cover fewer than
  // lodPixelsPerCell pixels marches lod = pixels / lodPixelsPerCell as many
  // samples (never below lodMinimum) and updates its light 1 / lod as rarely.
  // Continuous in distance, so nothing pops. 0: off.
  double lodPixelsPerCell = 2.0;
  double lodMinimum = 0.25;
  // A cloud whose box covers at most this many pixels across (its projection's larger side) is marched with the
  // other tiny clouds in one draw, from an 8^3 copy (tiny_cloud_atlas.h): its own draw costs more than its pixels.
  // 0: off.
  double tinyCloudPixels = 16.0;
  // A large grid's light is coarsened below lightScale (to 1/4 at most, keeping kMinCoarsenedLightCells along its
  // longest side) while a light cell spans at most this many optical depths at the density's peak
  // (lightScaleFor). 1.5: a 256^3 cloud in the default box gets a 64^3 light, which measured as close to the path
  // tracer as its 128^3 one (docs/clouds_rendering.md). 0: lightScale alone.
  double lightCellDepth = 1.5;
  // The shadow map (cloud_shadow_map.h), for hosts that ask for it.
  unsigned shadowMapSize = 512;     // texels a side
  double shadowDistance = 20000.0;  // metres a side, centred under the camera
  // A cloud's light holds the shadow of the clouds between it and the sun (cloud_occluders.h).
  bool interCloudShadows = true;
  // The frames a light update is spread over once a cloud is lit (cloud_light.h): 1 all at once; more, no
  // frame carries a whole update, and the light lags that many frames; 0 (every preset) as many as the update
  // budget needs and at least 3 for an update of half the budget or more, lightUpdateFramesFor()
  // (docs/clouds_rendering.md, "Spreading a light update").
  unsigned lightUpdateFrames = 0;
  // How a light update sweeps the light volume: by rays (every preset), or one slice a dispatch as the paper
  // does, the baseline the rays are measured against (cloud_bench --frame); the per-slice sweep is whole in the
  // frame it is due.
  LightSweepMethod lightSweep = LightSweepMethod::Rays;
  // The orders model's iterations of its scattering orders a light update takes on from the last (1 to 16;
  // light_orders.h): more, and the light of a changing cloud is closer to converged.
  unsigned scatteringOrders = 1;

  // "low", "medium" (the default), "high", "ultra"; throws engine::InputError otherwise.
  static CloudQuality preset(const std::string& name);
  void validate() const;
  std::string describe() const;
};

}  // namespace clouds
