#include "modules/clouds/render/cloud_quality.h"

#include <cstdio>

#include "engine/core/input_error.h"

namespace clouds {

CloudQuality CloudQuality::preset(const std::string& name) {
  CloudQuality q;
  if (name == "low") {
    q.samplesPerVoxel = 0.5;
    q.maxSteps = 512;
    // The light at half the density's resolution, as medium: on a quarter's cells (3-6 optical depths across) the
    // orders model overshoots, bias up to 1.5 (docs/reference.md).
    q.lightUpdateInterval = 0.2;
    q.transmittanceCutoff = 0.03;
    q.maxDistance = 60000.0;
    q.updateBudgetMs = 2.0;
    q.shadowMapSize = 256;
    q.temporal = 16;
    q.fullResolutionPixels = 0.0;  // low's trade: half resolution however small the clouds
    q.lightCellDepth = 3.0;  // low's trade: a 128^3 cloud's light at 1/4, 0.03-0.04 worse against the path tracer
  } else if (name == "medium") {
    // the defaults
  } else if (name == "high") {
    q.samplesPerVoxel = 2.0;
    q.maxSteps = 2048;
    q.lightScale = 1.0;
    q.densityRadius = 2;
    q.renderScale = 1.0;
    q.transmittanceCutoff = 0.005;
    q.updateBudgetMs = 8.0;
    q.shadowMapSize = 1024;
    q.temporal = 1;
    q.scatteringOrders = 2;
  } else if (name == "ultra") {
    q.samplesPerVoxel = 4.0;
    q.maxSteps = 4096;
    q.lightScale = 1.0;
    q.lightUpdateInterval = 0.0;
    q.densityRadius = 2;
    q.renderScale = 1.0;
    q.transmittanceCutoff = 0.001;
    q.maxDistance = 200000.0;
    q.updateBudgetMs = 0.0;  // every step and light update when due: the reference
    q.lodPixelsPerCell = 0.0;
    q.tinyCloudPixels = 0.0;
    q.lightCellDepth = 0.0;  // the light at lightScale whatever the grid: the reference
    q.temporal = 1;  // every pixel every frame: the reference
    q.shadowMapSize = 2048;
    q.scatteringOrders = 4;
  } else {
    throw engine::InputError("unknown cloud quality '" + name + "' (expected low, medium, high or ultra)");
  }
  return q;
}

void CloudQuality::validate() const {
  auto fail = [](const std::string& what) { throw engine::InputError("cloud quality: " + what); };
  if (!(samplesPerVoxel >= 0.01 && samplesPerVoxel <= 64)) fail("samples per voxel must be in [0.01, 64]");
  if (maxSteps < 1 || maxSteps > 4096) fail("max steps must be in [1, 4096]");
  if (lightScale != 1.0 && lightScale != 0.5 && lightScale != 0.25) fail("light scale must be 1, 0.5 or 0.25");
  if (!(lightUpdateInterval >= 0.0)) fail("the light update interval must be >= 0 seconds");
  if (densityRadius > 4) fail("density radius must be 0 to 4");
  if (renderScale != 1.0 && renderScale != 0.5) fail("render scale must be 1 or 0.5");
  if (!(fullResolutionPixels >= 0.0 && fullResolutionPixels <= 1e8)) fail("full resolution pixels must be in [0, 1e8] (0: off)");
  if (temporal != 1 && temporal != 4 && temporal != 16) fail("temporal must be 1 (off), 4 or 16");
  if (!(transmittanceCutoff >= 0.0 && transmittanceCutoff <= 1.0)) fail("transmittance cutoff must be in [0, 1]");
  if (!(maxDistance > 0.0 && maxDistance <= 1e7)) fail("max distance must be in (0, 1e7] metres");
  if (!(updateBudgetMs >= 0.0 && updateBudgetMs <= 1000.0)) fail("the update budget must be in [0, 1000] ms (0: no limit)");
  if (catchUpSteps < 1 || catchUpSteps > 10000) fail("catch-up steps must be 1 to 10000");
  if (!(lodPixelsPerCell >= 0.0 && lodPixelsPerCell <= 64.0)) fail("LOD pixels per cell must be in [0, 64] (0: off)");
  if (!(lodMinimum >= 0.01 && lodMinimum <= 1.0)) fail("the LOD minimum must be in [0.01, 1]");
  if (!(lightCellDepth >= 0.0 && lightCellDepth <= 100.0)) fail("light cell depth must be in [0, 100] (0: off)");
  if (!(tinyCloudPixels >= 0.0 && tinyCloudPixels <= 256.0)) fail("tiny cloud pixels must be in [0, 256] (0: off)");
  if (shadowMapSize < 16 || shadowMapSize > 8192) fail("the shadow map size must be 16 to 8192 texels");
  if (!(shadowDistance >= 100.0 && shadowDistance <= 1e6)) fail("the shadow distance must be in [100, 1e6] metres");
  if (lightUpdateFrames > 16) fail("light update frames must be 0 (as the update budget needs) to 16");
  if (lightSweep == LightSweepMethod::PerSlice && lightUpdateFrames > 1)
    fail("the per-slice light sweep is whole in one frame: light update frames must be 0 or 1 with it");
  if (scatteringOrders < 1 || scatteringOrders > 16) fail("scattering orders must be 1 to 16 iterations an update");
}

std::string CloudQuality::describe() const {
  char text[800];
  const std::string frames = lightUpdateFrames == 0 ? "as many frames as the budget needs" : std::to_string(lightUpdateFrames) + " frame(s)";
  std::snprintf(text, sizeof(text),
                "samples/voxel %.2f, max steps %u, light scale %.2f, light update %.3f s over %s, density radius %u, "
                "light cells up to %.2f optical depths, render scale %.2f (full up to %.0f px), jitter %s, temporal 1/%u, transmittance cutoff %.3f, "
                "max distance %.0f m, update budget %.1f ms, "
                "catch-up %u steps, LOD below %.2f px a cell down to %.2f, tiny clouds up to %.0f px, shadow map %u over %.0f m, inter-cloud shadows %s, "
                "light sweep %s, scattering orders %u an update",
                samplesPerVoxel, maxSteps, lightScale, lightUpdateInterval, frames.c_str(), densityRadius, lightCellDepth,
                renderScale, fullResolutionPixels,
                jitter ? "on" : "off", temporal, transmittanceCutoff, maxDistance, updateBudgetMs, catchUpSteps, lodPixelsPerCell,
                lodMinimum, tinyCloudPixels, shadowMapSize, shadowDistance, interCloudShadows ? "on" : "off",
                lightSweep == LightSweepMethod::Rays ? "by rays" : "per slice", scatteringOrders);
  return text;
}

}  // namespace clouds
