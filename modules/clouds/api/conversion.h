#pragma once
// Between the public plain-data types (vkclouds/*.h) and the module's own:
// the public ones hold no GLM or engine type, the module's are what its
// kernels take. Conversions to the module check every value (InputError
// naming the field) so nothing out of range reaches the GPU.
#include "modules/clouds/cloud_description.h"
#include "modules/clouds/render/cloud_quality.h"
#include "modules/clouds/render/cloud_view.h"
#include "vkclouds/cloud.h"
#include "vkclouds/frame.h"

namespace clouds::api {

CloudDescription toModule(const vkclouds::CloudDesc& desc);
vkclouds::CloudDesc toPublic(const CloudDescription& description);
vkclouds::Vec3 toPublic(const glm::dvec3& v);

CloudPlacement toModule(const vkclouds::Placement& placement);
Scattering toModule(const vkclouds::Optics& optics);  // validated

// Validated unless `validate` is false (for describing a value as it is).
CloudQuality toModule(const vkclouds::Quality& quality, bool validate = true);
vkclouds::Quality toPublic(const CloudQuality& quality);

// Also checks that the matrices are finite and invertible and that the
// projection's depth runs the way `view.depth` says.
CloudView toModule(const vkclouds::View& view);

}  // namespace clouds::api
