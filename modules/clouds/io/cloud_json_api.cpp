// The public JSON helper (vkclouds/cloud_json.h) over the module's readers.
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/core/input_error.h"
#include "engine/scene/json_object.h"
#include "modules/clouds/api/api_errors.h"
#include "modules/clouds/api/conversion.h"
#include "modules/clouds/io/ca_io.h"
#include "modules/clouds/io/cloud_json.h"
#include "vkclouds/cloud_json.h"

namespace vkclouds {
namespace {

// Two numbers of `key`: [lowest, highest] when `ordered`, else e.g. [x, z]; whole numbers when `whole` (a
// fraction would be truncated silently).
std::pair<double, double> two(const engine::JsonObject& o, std::string_view key, std::pair<double, double> fallback,
                              double min, double max, bool ordered, bool whole = false) {
  if (!o.has(key)) return fallback;
  const std::vector<double> values = o.numbers(key, min, max);
  if (values.size() != 2 || (ordered && values[0] > values[1]))
    o.fail(key, ordered ? "expected [lowest, highest]" : "expected [x, z]");
  if (whole && (values[0] != std::floor(values[0]) || values[1] != std::floor(values[1]))) o.fail(key, "expected whole numbers");
  return {values[0], values[1]};
}

Vec3 vec3Of(glm::vec3 v) { return {v.x, v.y, v.z}; }
glm::vec3 glmOf(Vec3 v) { return {v.x, v.y, v.z}; }

}  // namespace

Error parseFieldJson(const std::string& json, const std::string& where, const std::string& baseDirectory, CloudField& field) {
  return clouds::api::guarded("vkclouds::parseFieldJson", [&] {
    const nlohmann::json document = engine::parseJson(json, where);
    const engine::JsonObject o(document, where);
    o.allowKeys({"count", "area", "altitude", "size_min", "size_max", "grid", "seed", "wind", "overlap", "warm_up", "cloud",
                 "simulations", "random_orientation"});
    CloudField f = field;
    f.count = static_cast<uint32_t>(o.integer("count", static_cast<int>(f.count), 1, static_cast<int>(kMaxFieldClouds)));
    if (o.has("area")) {
      const engine::JsonObject area = o.object("area");
      area.allowKeys({"center", "size"});
      const auto [cx, cz] = two(area, "center", {f.areaCenterX, f.areaCenterZ}, -1e7, 1e7, false);
      const auto [sx, sz] = two(area, "size", {f.areaSizeX, f.areaSizeZ}, 1, 1e7, false);
      f.areaCenterX = static_cast<float>(cx);
      f.areaCenterZ = static_cast<float>(cz);
      f.areaSizeX = static_cast<float>(sx);
      f.areaSizeZ = static_cast<float>(sz);
    }
    const auto [lo, hi] = two(o, "altitude", {f.altitudeMin, f.altitudeMax}, -1e6, 1e6, true);
    f.altitudeMin = static_cast<float>(lo);
    f.altitudeMax = static_cast<float>(hi);
    f.sizeMin = vec3Of(o.vec3("size_min", glmOf(f.sizeMin), 1.0f, 1e6f));
    f.sizeMax = vec3Of(o.vec3("size_max", glmOf(f.sizeMax), 1.0f, 1e6f));
    const auto [gridLo, gridHi] = two(o, "grid", {f.gridMin, f.gridMax}, 8, 512, true, true);
    f.gridMin = static_cast<uint32_t>(gridLo);
    f.gridMax = static_cast<uint32_t>(gridHi);
    f.seed = o.unsignedInteger("seed", f.seed);
    f.wind = vec3Of(o.vec3("wind", glmOf(f.wind), -1e4f, 1e4f));
    f.overlap = static_cast<float>(o.number("overlap", f.overlap, 0, 1));
    const auto [warmLo, warmHi] = two(o, "warm_up", {f.warmUpMin, f.warmUpMax}, 0, 100000, true, true);
    f.warmUpMin = static_cast<uint32_t>(warmLo);
    f.warmUpMax = static_cast<uint32_t>(warmHi);
    f.simulations = static_cast<uint32_t>(o.integer("simulations", static_cast<int>(f.simulations), 0, 4096));
    f.randomOrientation = o.boolean("random_orientation", f.randomOrientation);
    if (o.has("cloud")) f.cloud = clouds::api::toPublic(clouds::parseCloud(o.object("cloud"), baseDirectory));
    field = f;
  });
}

Error parseCloudJson(const std::string& json, const std::string& where, const std::string& baseDirectory, CloudDesc& cloud) {
  return clouds::api::guarded("vkclouds::parseCloudJson", [&] {
    const nlohmann::json document = engine::parseJson(json, where);
    cloud = clouds::api::toPublic(clouds::parseCloud(engine::JsonObject(document, where), baseDirectory));
  });
}

Error loadCloudFile(const std::string& path, CloudDesc& cloud) {
  return clouds::api::guarded("vkclouds::loadCloudFile", [&] { cloud = clouds::api::toPublic(clouds::loadCloudFile(path)); });
}

Error loadStaticDensity(const std::string& path, StaticDensity& density) {
  return clouds::api::guarded("vkclouds::loadStaticDensity", [&] {
    clouds::GridSize grid;
    density.values = clouds::loadDensity(path, grid);
    density.gridX = grid.x;
    density.gridY = grid.y;
    density.gridZ = grid.z;
  });
}

Error parseQualityJson(const std::string& json, const std::string& where, Quality& quality) {
  return clouds::api::guarded("vkclouds::parseQualityJson", [&] {
    const nlohmann::json document = engine::parseJson(json, where);
    clouds::CloudQuality q = clouds::api::toModule(quality);
    clouds::applyQuality(q, engine::JsonObject(document, where));
    quality = clouds::api::toPublic(q);
  });
}

}  // namespace vkclouds
