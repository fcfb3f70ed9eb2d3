// The public JSON helper (vkclouds/cloud_json.h) over the module's readers.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/core/input_error.h"
#include "modules/clouds/api/api_errors.h"
#include "modules/clouds/api/conversion.h"
#include "modules/clouds/io/ca_io.h"
#include "modules/clouds/io/cloud_json.h"
#include "vkclouds/cloud_json.h"

namespace vkclouds {
namespace {

nlohmann::json parseText(const std::string& json, const std::string& where) {
  try {
    return nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw engine::InputError(where + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

Error parseCloudJson(const std::string& json, const std::string& where, const std::string& baseDirectory, CloudDesc& cloud) {
  return clouds::api::guarded("vkclouds::parseCloudJson", [&] {
    const nlohmann::json document = parseText(json, where);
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
    const nlohmann::json document = parseText(json, where);
    clouds::CloudQuality q = clouds::api::toModule(quality);
    clouds::applyQuality(q, engine::JsonObject(document, where));
    quality = clouds::api::toPublic(q);
  });
}

}  // namespace vkclouds
