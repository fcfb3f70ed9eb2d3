#pragma once
// vkclouds: an optional helper (target vkclouds::clouds_json, which brings
// nlohmann-json) that reads and writes cloud descriptions and quality settings as
// JSON as vkclouds' scene files write them; the keys are listed in
// docs/clouds_simulation.md and docs/clouds_rendering.md. The core library
// needs none of it.
#include <array>
#include <string>
#include <string_view>

#include "vkclouds/cloud.h"
#include "vkclouds/cloud_field.h"
#include "vkclouds/error.h"
#include "vkclouds/export.h"
#include "vkclouds/frame.h"

namespace vkclouds {

// The keys of a cloud description that set up its simulation (the automaton and its start). A static density
// ("density_file") has none: beside it they are refused, as they would have no effect.
inline constexpr std::array<std::string_view, 12> kSimulationKeys = {
    "grid", "rule", "t_ext", "seed", "steps_per_second", "warm_up_steps", "dynamics", "shape", "probabilities", "init",
    "wind", "density"};

// `where` names the text in messages ("scene.json: clouds[0]"); a
// "density_file" is read relative to `baseDirectory` (a .npy of float32 (Z, Y, X)).
VKCLOUDS_API Error parseCloudJson(const std::string& json, const std::string& where, const std::string& baseDirectory, CloudDesc& cloud);
VKCLOUDS_API Error loadCloudFile(const std::string& path, CloudDesc& cloud);
// A static density from a .npy file of float32 (Z, Y, X) values in [0, 1].
VKCLOUDS_API Error loadStaticDensity(const std::string& path, StaticDensity& density);
// A "cloud_field" object over `field`'s defaults:
//   {"count": 64, "area": {"center": [0, -6000], "size": [12000, 10000]}, "altitude": [1100, 1600],
//    "size_min": [700, 450, 700], "size_max": [1600, 900, 1600], "grid": [20, 36], "seed": 1,
//    "wind": [6, 0, 0], "overlap": 0, "warm_up": [20, 90], "simulations": 0, "cloud": { a cloud description: the template }}
VKCLOUDS_API Error parseFieldJson(const std::string& json, const std::string& where, const std::string& baseDirectory,
                                  CloudField& field);
// A "cloud_quality" object: {"preset": "high", "samples_per_voxel": 2, ...}, applied over `quality`.
VKCLOUDS_API Error parseQualityJson(const std::string& json, const std::string& where, Quality& quality);

// The writers: JSON that the readers above read back to the same value. A static cloud's density is not
// written into the text: `densityFile` names the .npy the caller saves it to (engine::writeNpy, (Z, Y, X) float32).
VKCLOUDS_API Error writeCloudJson(const CloudDesc& cloud, const std::string& densityFile, std::string& json);
// Every knob (no preset name), so that later changes of the presets do not change a saved scene.
VKCLOUDS_API Error writeQualityJson(const Quality& quality, std::string& json);

}  // namespace vkclouds
