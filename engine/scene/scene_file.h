#pragma once
// The scene description file (JSON): camera, sun and sky, the terrain asset,
// and sections owned by modules (e.g. "clouds"), kept as raw JSON for them.
//
//   { "camera": {"position": [0, 300, 2500], "yaw": 0, "pitch": 4, "fov": 60},
//     "sun": {"azimuth": 135, "elevation": 35, "intensity": 3, "color": [1, 0.96, 0.9]},
//     "sky": {"zenith": [...], "horizon": [...], "fog_density": 6e-5, "fog_height_falloff": 4e-4},
//     "terrain": "terrain.glb", "terrain_detail": 1 }
//
// Relative asset paths are relative to the scene file.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scene/camera.h"
#include "engine/scene/environment.h"

namespace engine {

struct SceneFile {
  Camera camera;
  Environment environment;
  std::optional<std::filesystem::path> terrain;
  std::optional<float> terrainDetail;  // ViewPoint::detail of the terrain's levels of detail
  nlohmann::json document;  // the whole file, for modules' own sections
};

// `moduleKeys` are top-level keys owned by modules; any other unknown key is an error.
SceneFile loadSceneFile(const std::filesystem::path& file, const std::vector<std::string>& moduleKeys = {});
SceneFile parseScene(const nlohmann::json& document, const std::string& name, const std::filesystem::path& baseDirectory,
                     const std::vector<std::string>& moduleKeys = {});

// The engine's keys of `scene` (not its document), which parseScene reads back to the same values; the
// terrain is written relative to `baseDirectory` (the saved file's folder) when it lies below it.
nlohmann::json sceneJson(const SceneFile& scene, const std::filesystem::path& baseDirectory);

}  // namespace engine
