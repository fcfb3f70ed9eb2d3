#include "modules/clouds/api/conversion.h"

#include <cmath>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "engine/core/input_error.h"

namespace clouds::api {

vkclouds::Vec3 toPublic(const glm::dvec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

namespace {

using clouds::api::toPublic;  // the vector's, beside the overloads below (they would hide it)
glm::dvec3 toModule(const vkclouds::Vec3& v) { return {v.x, v.y, v.z}; }

void requireFinite(const glm::dvec3& v, const std::string& what) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw engine::InputError(what + " must be finite, got (" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " +
                             std::to_string(v.z) + ")");
}

NeighbourRule toModule(vkclouds::Rule rule) {
  switch (rule) {
    case vkclouds::Rule::Dobashi: return NeighbourRule::Dobashi;
    case vkclouds::Rule::DobashiWind: return NeighbourRule::DobashiWind;
    case vkclouds::Rule::Fan2014: return NeighbourRule::Fan2014;
  }
  throw engine::InputError("simulation.rule: " + std::to_string(static_cast<int>(rule)) + " is not a vkclouds::Rule");
}

vkclouds::Rule toPublic(NeighbourRule rule) {
  switch (rule) {
    case NeighbourRule::Dobashi: return vkclouds::Rule::Dobashi;
    case NeighbourRule::DobashiWind: return vkclouds::Rule::DobashiWind;
    case NeighbourRule::Fan2014: return vkclouds::Rule::Fan2014;
  }
  return vkclouds::Rule::Fan2014;
}

SimulationSettings toModule(const vkclouds::Simulation& s) {
  SimulationSettings settings;
  CaConfig& ca = settings.ca;
  ca.size = {s.gridX, s.gridY, s.gridZ};
  ca.rule = toModule(s.rule);
  ca.extinctionDelay = s.extinctionDelay;
  ca.seed = s.seed;
  if (!s.shape.empty()) {
    ca.shape.clear();
    for (const vkclouds::Ellipsoid& e : s.shape)
      ca.shape.push_back({glm::vec3(toModule(e.center)), glm::vec3(toModule(e.radii))});
  }
  ca.probabilities = {s.humidity, s.activation, s.extinction, s.extinctionTopBoost};
  ca.initial = {s.dobashiInitialState, s.initialHumidity, s.initialActivation};
  ca.wind.enabled = s.wind;
  ca.wind.bottom = s.windBottom;
  ca.wind.top = s.windTop;
  ca.wind.layers = s.windLayers;
  settings.densityRadius = s.densityRadius;
  settings.densityPrecision = s.floatDensity ? DensityPrecision::Float : DensityPrecision::Half;
  settings.stepsPerSecond = s.stepsPerSecond;
  settings.dynamics = s.dynamics;
  ca.validate();
  if (!(s.stepsPerSecond > 0.0 && s.stepsPerSecond <= 10000.0))
    throw engine::InputError("simulation.stepsPerSecond must be in (0, 10000], got " + std::to_string(s.stepsPerSecond));
  if (s.densityRadius > 4) throw engine::InputError("simulation.densityRadius must be 0 to 4, got " + std::to_string(s.densityRadius));
  if (s.warmUpSteps > 100000) throw engine::InputError("simulation.warmUpSteps must be at most 100000, got " + std::to_string(s.warmUpSteps));
  return settings;
}

vkclouds::Simulation toPublic(const SimulationSettings& settings, uint32_t warmUpSteps, bool densityRadiusGiven) {
  const CaConfig& ca = settings.ca;
  vkclouds::Simulation s;
  s.gridX = ca.size.x;
  s.gridY = ca.size.y;
  s.gridZ = ca.size.z;
  s.rule = toPublic(ca.rule);
  s.extinctionDelay = ca.extinctionDelay;
  s.seed = ca.seed;
  if (ca.shape != CaConfig::defaultShape())  // the default cumulus stays the empty list it was given as
    for (const Ellipsoid& e : ca.shape) s.shape.push_back({toPublic(glm::dvec3(e.center)), toPublic(glm::dvec3(e.radii))});
  s.humidity = ca.probabilities.humidity;
  s.activation = ca.probabilities.activation;
  s.extinction = ca.probabilities.extinction;
  s.extinctionTopBoost = ca.probabilities.extinctionTopBoost;
  s.dobashiInitialState = ca.initial.dobashiThresholds;
  s.initialHumidity = ca.initial.humidity;
  s.initialActivation = ca.initial.activation;
  s.wind = ca.wind.enabled;
  s.windBottom = ca.wind.bottom;
  s.windTop = ca.wind.top;
  s.windLayers = ca.wind.layers;
  s.densityRadius = densityRadiusGiven ? settings.densityRadius : 0;
  s.floatDensity = settings.densityPrecision == DensityPrecision::Float;
  s.stepsPerSecond = settings.stepsPerSecond;
  s.dynamics = settings.dynamics;
  s.warmUpSteps = warmUpSteps;
  return s;
}

}  // namespace


CloudPlacement toModule(const vkclouds::Placement& p) {
  CloudPlacement placement{toModule(p.center), toModule(p.size), toModule(p.velocity)};
  requireFinite(placement.center, "placement.center");
  requireFinite(placement.velocity, "placement.velocity");
  requireFinite(placement.size, "placement.size");
  if (!(placement.size.x > 0.0 && placement.size.y > 0.0 && placement.size.z > 0.0))
    throw engine::InputError("placement.size must be positive on every axis");
  if (p.quarterTurns > 3)
    throw engine::InputError("placement.quarterTurns must be 0 to 3, got " + std::to_string(p.quarterTurns));
  placement.orientation = p.quarterTurns + (p.mirrored ? 4u : 0u);
  return placement;
}

namespace {

ScatteringModel toModule(vkclouds::ScatteringModel model) {
  switch (model) {
    case vkclouds::ScatteringModel::Escape: return ScatteringModel::Escape;
    case vkclouds::ScatteringModel::Octaves: return ScatteringModel::Octaves;
    case vkclouds::ScatteringModel::Orders: return ScatteringModel::Orders;
  }
  throw engine::InputError("optics: model " + std::to_string(static_cast<int>(model)) + " is not Escape, Octaves or Orders");
}

vkclouds::ScatteringModel toPublic(ScatteringModel model) {
  switch (model) {
    case ScatteringModel::Escape: return vkclouds::ScatteringModel::Escape;
    case ScatteringModel::Octaves: return vkclouds::ScatteringModel::Octaves;
    case ScatteringModel::Orders: break;
  }
  return vkclouds::ScatteringModel::Orders;
}

}  // namespace

Scattering toModule(const vkclouds::Optics& o) {
  Scattering s;
  s.extinction = o.extinction;
  s.albedo = o.albedo;
  s.ambient = o.ambient;
  s.forwardSolidAngle = o.forwardSolidAngle;
  s.phase = {o.phaseG, o.phaseG2, o.phaseWeight2};
  s.multiple = {toModule(o.model), o.octaves, o.octaveAttenuation, o.octaveContribution, o.octaveEccentricity, o.escape, o.orders};
  s.validate("optics");
  return s;
}

CloudDescription toModule(const vkclouds::CloudDesc& desc) {
  CloudDescription cloud;
  cloud.placement = toModule(desc.placement);
  cloud.scattering = toModule(desc.optics);
  if (desc.isStatic) {
    const vkclouds::StaticDensity& d = desc.staticDensity;
    auto volume = std::make_shared<StaticVolume>();
    volume->grid = {d.gridX, d.gridY, d.gridZ};
    if (d.gridX == 0 || d.gridY == 0 || d.gridZ == 0 || d.gridX > 4096 || d.gridY > 4096 || d.gridZ > 4096)
      throw engine::InputError("staticDensity: the grid must be 1 to 4096 cells on each axis, got " + volume->grid.text());
    if (d.values.size() != volume->grid.voxels())
      throw engine::InputError("staticDensity: " + std::to_string(d.values.size()) + " values for a " + volume->grid.text() +
                               " grid (" + std::to_string(volume->grid.voxels()) + " expected)");
    for (std::size_t i = 0; i < d.values.size(); ++i)
      if (!(d.values[i] >= 0.0f && d.values[i] <= 1.0f))
        throw engine::InputError("staticDensity: value " + std::to_string(i) + " is " + std::to_string(d.values[i]) +
                                 ", outside [0, 1]");
    volume->values = d.values;
    cloud.staticDensity = volume;
    return cloud;
  }
  cloud.simulation = toModule(desc.simulation);
  cloud.densityRadiusGiven = desc.simulation.densityRadius != 0;
  cloud.warmUpSteps = desc.simulation.warmUpSteps;
  return cloud;
}

vkclouds::CloudDesc toPublic(const CloudDescription& cloud) {
  vkclouds::CloudDesc desc;
  desc.simulation = toPublic(cloud.simulation, cloud.warmUpSteps, cloud.densityRadiusGiven);
  if (cloud.staticDensity) {
    desc.isStatic = true;
    desc.staticDensity = {cloud.staticDensity->grid.x, cloud.staticDensity->grid.y, cloud.staticDensity->grid.z,
                          cloud.staticDensity->values};
  }
  desc.placement = {toPublic(cloud.placement.center), toPublic(cloud.placement.size), toPublic(cloud.placement.velocity),
                    cloud.placement.orientation & 3u, (cloud.placement.orientation & 4u) != 0u};
  const Scattering& s = cloud.scattering;
  desc.optics = {s.extinction, s.albedo, s.ambient, s.forwardSolidAngle, s.phase.g1, s.phase.g2, s.phase.weight2,
                 toPublic(s.multiple.model), s.multiple.octaves, s.multiple.attenuation, s.multiple.contribution,
                 s.multiple.eccentricity, s.multiple.escape, s.multiple.orders};
  return desc;
}

CloudQuality toModule(const vkclouds::Quality& q, bool validate) {
  CloudQuality quality;
  quality.samplesPerVoxel = q.samplesPerVoxel;
  quality.maxSteps = q.maxSteps;
  quality.lightScale = q.lightScale;
  quality.lightUpdateInterval = q.lightUpdateInterval;
  quality.densityRadius = q.densityRadius;
  quality.renderScale = q.renderScale;
  quality.jitter = q.jitter;
  quality.transmittanceCutoff = q.transmittanceCutoff;
  quality.maxDistance = q.maxDistance;
  quality.updateBudgetMs = q.updateBudgetMs;
  quality.catchUpSteps = q.catchUpSteps;
  quality.lodPixelsPerCell = q.lodPixelsPerCell;
  quality.lodMinimum = q.lodMinimum;
  quality.shadowMapSize = q.shadowMapSize;
  quality.shadowDistance = q.shadowDistance;
  quality.interCloudShadows = q.interCloudShadows;
  quality.temporal = q.temporal;
  quality.lightUpdateFrames = q.lightUpdateFrames;
  quality.lightSweep = q.lightSweep == vkclouds::LightSweep::PerSlice ? LightSweepMethod::PerSlice : LightSweepMethod::Rays;
  quality.scatteringOrders = q.scatteringOrders;
  quality.tinyCloudPixels = q.tinyCloudPixels;
  quality.lightCellDepth = q.lightCellDepth;
  quality.fullResolutionPixels = q.fullResolutionPixels;
  if (validate) quality.validate();
  return quality;
}

vkclouds::Quality toPublic(const CloudQuality& q) {
  return {q.samplesPerVoxel, q.maxSteps, q.lightScale, q.lightUpdateInterval, q.densityRadius, q.renderScale, q.jitter,
          q.transmittanceCutoff, q.maxDistance, q.updateBudgetMs, q.catchUpSteps, q.lodPixelsPerCell,
          q.lodMinimum, q.shadowMapSize, q.shadowDistance, q.interCloudShadows, q.temporal, q.lightUpdateFrames,
          q.lightSweep == LightSweepMethod::PerSlice ? vkclouds::LightSweep::PerSlice : vkclouds::LightSweep::Rays,
          q.scatteringOrders, q.tinyCloudPixels, q.lightCellDepth, q.fullResolutionPixels};
}

CloudView toModule(const vkclouds::View& v) {
  CloudView view;
  view.view = glm::dmat4(glm::make_mat4(v.view));
  view.projection = glm::dmat4(glm::make_mat4(v.projection));
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(v.view[i]) || !std::isfinite(v.projection[i]))
      throw engine::InputError("view: the view and projection matrices must be finite");
  const glm::dmat4& p = view.projection;
  if (!(std::abs(p[2][3]) == 1.0 && p[3][3] == 0.0 && p[0][3] == 0.0 && p[1][3] == 0.0))
    throw engine::InputError("view: the projection must be a perspective one whose clip w is +-view z (column 3 = (0, 0, +-1, 0))");
  const glm::dmat4 viewProjection = view.projection * view.view;
  if (!(std::abs(glm::determinant(viewProjection)) > 0.0))
    throw engine::InputError("view: projection * view is not invertible");
  view.cameraPosition = toModule(v.cameraPosition);
  requireFinite(view.cameraPosition, "view.cameraPosition");
  view.depth = {v.depth == vkclouds::DepthDirection::Reversed, v.infiniteFar};
  // A point a little in front of the camera must project nearer than one far in front of it.
  const double ahead = -p[2][3];  // view-space z in front of the camera: -1 for clip w = -z (right-handed)
  const glm::dvec4 nearClip = view.projection * glm::dvec4(0.0, 0.0, -ahead, 1.0);
  const glm::dvec4 farClip = view.projection * glm::dvec4(0.0, 0.0, -1000.0 * ahead, 1.0);
  const double nearDepth = nearClip.z / nearClip.w, farDepth = farClip.z / farClip.w;
  if (view.depth.reversed ? !(nearDepth > farDepth) : !(nearDepth < farDepth))
    throw engine::InputError(std::string("view: the projection's depth does not run as view.depth says (") +
                             (view.depth.reversed ? "reversed" : "standard") + "; depth " + std::to_string(nearDepth) +
                             " at 1 m, " + std::to_string(farDepth) + " at 1000 m)");
  view.sunDirection = toModule(v.sunDirection);
  requireFinite(view.sunDirection, "view.sunDirection");
  if (!(glm::length(view.sunDirection) > 0.0)) throw engine::InputError("view.sunDirection must not be zero");
  view.sunDirection = glm::normalize(view.sunDirection);
  view.sunRadiance = toModule(v.sunRadiance);
  view.ambientRadiance = toModule(v.ambientRadiance);
  view.haze = {v.hazeDensity, v.hazeHeightFalloff, toModule(v.hazeZenith), toModule(v.hazeHorizon)};
  for (const glm::dvec3* radiance : {&view.sunRadiance, &view.ambientRadiance, &view.haze.zenith, &view.haze.horizon})
    if (!(glm::all(glm::greaterThanEqual(*radiance, glm::dvec3(0.0))) && glm::all(glm::lessThan(*radiance, glm::dvec3(1e30)))))
      throw engine::InputError("view: radiances must be finite and not negative");
  if (!(v.hazeDensity >= 0.0f && std::isfinite(v.hazeDensity)) || !(v.hazeHeightFalloff >= 0.0f && std::isfinite(v.hazeHeightFalloff)))
    throw engine::InputError("view: hazeDensity and hazeHeightFalloff must be finite and not negative");
  view.frameIndex = v.frameIndex;
  return view;
}

}  // namespace clouds::api
