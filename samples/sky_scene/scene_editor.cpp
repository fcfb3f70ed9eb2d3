#include "samples/sky_scene/scene_editor.h"

#include <cmath>
#include <numbers>

#include "samples/sky_scene/clouds_adapter.h"

namespace sky_scene {

SunAngles sunAtHour(double hours, float noonElevationDegrees) {
  const double h = std::fmod(std::fmod(hours, 24.0) + 24.0, 24.0);
  const double azimuth = std::fmod(15.0 * h, 360.0);  // 90 at 6, 180 at 12, 270 at 18
  const double elevation = noonElevationDegrees * std::sin(std::numbers::pi * (h - 6.0) / 12.0);
  return {static_cast<float>(azimuth), static_cast<float>(elevation)};
}

SceneEditor::SceneEditor(SkyRenderer& renderer)
    : renderer_(renderer), placedAt_(renderer.settings().clouds.size(), 0.0) {}

uint32_t SceneEditor::densitySource(uint32_t cloud) const {
  const std::vector<uint32_t>& densityOf = scene().densityOf;
  return cloud < densityOf.size() ? densityOf[cloud] : cloud;
}

vkclouds::CloudId SceneEditor::id(uint32_t cloud) const { return renderer_.cloudIds().at(cloud); }

vkclouds::Vec3 SceneEditor::centerAt(uint32_t cloud, double seconds) const {
  const vkclouds::Placement& p = scene().clouds.at(cloud).placement;
  const auto t = static_cast<float>(std::max(0.0, seconds - placedAt_[cloud]));
  return {p.center.x + p.velocity.x * t, p.center.y + p.velocity.y * t, p.center.z + p.velocity.z * t};
}

void SceneEditor::setSun(float azimuthDegrees, float elevationDegrees) {
  renderer_.settings().environment.sunAzimuthDegrees = azimuthDegrees;
  renderer_.settings().environment.sunElevationDegrees = elevationDegrees;
}

void SceneEditor::setExposure(float exposure) { renderer_.settings().tonemap.exposure = exposure; }

void SceneEditor::setCloudShadows(bool on) { renderer_.settings().cloudShadows = on; }

void SceneEditor::setQuality(const vkclouds::Quality& quality) {
  throwOnError(renderer_.clouds().setQuality(quality));
  renderer_.settings().quality = quality;
}

void SceneEditor::setOptics(uint32_t cloud, const vkclouds::Optics& optics) {
  throwOnError(renderer_.clouds().setOptics(id(cloud), optics));
  renderer_.settings().clouds.at(cloud).optics = optics;
}

void SceneEditor::setSimulation(uint32_t cloud, const vkclouds::Simulation& simulation) {
  const uint32_t source = densitySource(cloud);
  throwOnError(renderer_.clouds().setSimulation(id(source), simulation));
  SceneSettings& settings = renderer_.settings();
  for (uint32_t i = 0; i < settings.clouds.size(); ++i)
    if (densitySource(i) == source) settings.clouds[i].simulation = simulation;
}

void SceneEditor::stepSimulation(uint32_t cloud) { throwOnError(renderer_.clouds().stepSimulation(id(densitySource(cloud)), 1)); }

void SceneEditor::restart(uint32_t cloud, bool reseed, double seconds) {
  const uint32_t source = densitySource(cloud);
  SceneSettings& settings = renderer_.settings();
  if (reseed) ++settings.clouds[source].simulation.seed;
  for (uint32_t i = 0; i < settings.clouds.size(); ++i) {
    if (densitySource(i) != source) continue;
    settings.clouds[i].placement.center = centerAt(i, seconds);  // a restart does not move the cloud back
    settings.clouds[i].simulation = settings.clouds[source].simulation;
    placedAt_[i] = seconds;
  }
  renderer_.restartCloud(source);
}

SceneSettings SceneEditor::snapshot(const engine::Camera& camera, double seconds) const {
  SceneSettings saved = scene();
  saved.camera = camera;
  for (uint32_t i = 0; i < saved.clouds.size(); ++i) {
    vkclouds::CloudDesc& cloud = saved.clouds[i];
    cloud.placement.center = centerAt(i, seconds);
    if (cloud.isStatic || densitySource(i) != i) continue;
    vkclouds::CloudStatus status;
    throwOnError(renderer_.clouds().cloudStatus(id(i), status));
    cloud.simulation.warmUpSteps = static_cast<uint32_t>(std::min<uint64_t>(status.steps, 100000));
  }
  return saved;
}

}  // namespace sky_scene
