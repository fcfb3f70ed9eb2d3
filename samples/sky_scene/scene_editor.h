#pragma once
// The live scene behind sky_scene's panel: each edit changes the renderer's
// settings and tells the clouds module only what the edit needs (new optics
// relight a cloud and step nothing; new CA probabilities go on from the
// current state; only reset and reseed start a simulation again), so that
// the panel's logic is testable without a window or ImGui.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "samples/sky_scene/sky_renderer.h"

namespace sky_scene {

// The sun's path over a day, hours in [0, 24): rises in the east (+x, azimuth 90) at 6, stands in the south
// (+z, azimuth 180) at `noonElevation` at 12 and sets in the west at 18; below the horizon at night.
struct SunAngles {
  float azimuthDegrees, elevationDegrees;
};
SunAngles sunAtHour(double hours, float noonElevationDegrees = 60.0f);

class SceneEditor {
 public:
  explicit SceneEditor(SkyRenderer& renderer);

  const SceneSettings& scene() const { return renderer_.settings(); }
  // The cloud clouds[cloud] shows the density of (itself, or the cloud it is an instance of).
  uint32_t densitySource(uint32_t cloud) const;

  void setSun(float azimuthDegrees, float elevationDegrees);
  void setExposure(float exposure);
  void setCloudShadows(bool on);
  void setQuality(const vkclouds::Quality& quality);
  // Relights the cloud (its simulation goes on).
  void setOptics(uint32_t cloud, const vkclouds::Optics& optics);
  // The simulation clouds[cloud] shows goes on from its current state with the new rule, t_ext,
  // probabilities, rate or dynamics (vkclouds::Context::setSimulation), for every cloud that shows it.
  void setSimulation(uint32_t cloud, const vkclouds::Simulation& simulation);
  // One CA step now (for a paused cloud).
  void stepSimulation(uint32_t cloud);
  // Starts the simulation again from its warm-up, with a new seed if `reseed`, where the cloud has drifted to
  // by `seconds`.
  void restart(uint32_t cloud, bool reseed, double seconds);

  // The scene as it stands at `seconds` seen from `camera`, as saveSceneFile writes it: each cloud where it
  // has drifted to, and a simulation's warm-up the steps it has run (it reopens at its last whole step; the
  // same state when its CA settings did not change on the way).
  SceneSettings snapshot(const engine::Camera& camera, double seconds) const;

 private:
  vkclouds::CloudId id(uint32_t cloud) const;
  // Where the cloud's box centre is at `seconds`: it drifts from where it was last placed.
  vkclouds::Vec3 centerAt(uint32_t cloud, double seconds) const;

  SkyRenderer& renderer_;
  std::vector<double> placedAt_;  // per cloud: the time its drift starts from its placement's centre
};

}  // namespace sky_scene
