// The public API's free functions over its plain types.
#include "modules/clouds/api/conversion.h"
#include "vkclouds/error.h"
#include "vkclouds/frame.h"

namespace vkclouds {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::None: return "none";
    case ErrorCode::InvalidArgument: return "invalid argument";
    case ErrorCode::InvalidUsage: return "invalid usage";
    case ErrorCode::MissingFeature: return "missing feature";
    case ErrorCode::OutOfMemory: return "out of memory";
    case ErrorCode::VulkanError: return "Vulkan error";
  }
  return "unknown error code";
}

std::string Error::message() const {
  if (ok()) return where + ": no error";
  return where + ": " + what + " (" + errorCodeName(code) + ")";
}

Quality qualityPreset(QualityPreset preset) {
  static constexpr const char* kNames[] = {"low", "medium", "high", "ultra"};
  return clouds::api::toPublic(clouds::CloudQuality::preset(kNames[static_cast<int>(preset) & 3]));
}

Optics Optics::octavesModel() {
  const clouds::Scattering octaves = clouds::Scattering::octavesModel();  // the module's defaults, one place
  Optics optics;
  optics.model = ScatteringModel::Octaves;
  optics.ambient = octaves.ambient;
  optics.octaveAttenuation = octaves.multiple.attenuation;
  optics.octaveContribution = octaves.multiple.contribution;
  optics.octaveEccentricity = octaves.multiple.eccentricity;
  return optics;
}

Optics Optics::escapeModel() {
  const clouds::MultipleScattering escape = clouds::MultipleScattering::escapeModel();
  Optics optics;
  optics.model = ScatteringModel::Escape;
  optics.octaveAttenuation = escape.attenuation;
  optics.octaveContribution = escape.contribution;
  optics.octaveEccentricity = escape.eccentricity;
  optics.escape = escape.escape;
  return optics;
}

std::string describe(const Quality& quality) { return clouds::api::toModule(quality, false).describe(); }

}  // namespace vkclouds
