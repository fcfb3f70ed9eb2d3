#pragma once
// Cloud descriptions and quality settings from JSON, as scene files and
// `cloudsim --cloud` write them (the keys are listed in cloud_description.h).
#include <filesystem>
#include <string>

#include "engine/scene/json_object.h"
#include "modules/clouds/cloud_description.h"
#include "modules/clouds/render/cloud_quality.h"

namespace clouds {

// Throws engine::InputError naming `where` and the key for bad values. A
// density_file (relative to `baseDirectory`) is read here.
CloudDescription parseCloud(const engine::JsonObject& object, const std::filesystem::path& baseDirectory = {});
CloudDescription loadCloudFile(const std::string& file);

// Overrides from a scene file's "cloud_quality" object.
void applyQuality(CloudQuality& quality, const engine::JsonObject& object);

}  // namespace clouds
