#pragma once
// vkclouds: a field of clouds (the paper's Fig. 9), placed by a seeded
// generator instead of listed one by one. Every cloud is the template
// `cloud` with its own seed, box, grid and warm-up:
//
//   vkclouds::CloudField field;
//   field.count = 64;
//   std::vector<vkclouds::CloudDesc> clouds;
//   if (vkclouds::Error e = vkclouds::generateField(field, clouds)) log(e.message());
//   for (const vkclouds::CloudDesc& c : clouds) context->addCloud(c, id);
#include <cstdint>
#include <vector>

#include "vkclouds/cloud.h"
#include "vkclouds/error.h"
#include "vkclouds/export.h"

namespace vkclouds {

// The most clouds a field places (and a scene file lists, with its field's).
inline constexpr uint32_t kMaxFieldClouds = 4096;

struct CloudField {
  uint32_t count = 64;  // 1 to kMaxFieldClouds
  // The area the boxes' centres fall in, metres on the ground (x, z): centre and size.
  float areaCenterX = 0.0f, areaCenterZ = -6000.0f;
  float areaSizeX = 12000.0f, areaSizeZ = 10000.0f;
  float altitudeMin = 1100.0f, altitudeMax = 1600.0f;  // of the boxes' bottoms
  // Box sizes, drawn per cloud between the two (one random fraction for all three axes: a cloud keeps its proportions).
  Vec3 sizeMin{700.0f, 450.0f, 700.0f};
  Vec3 sizeMax{1600.0f, 900.0f, 1600.0f};
  // CA cells along the box's longest side, from the smallest box to the largest; the other sides in proportion.
  uint32_t gridMin = 20, gridMax = 36;
  uint32_t seed = 1;
  Vec3 wind{6.0f, 0.0f, 0.0f};  // every cloud drifts with it, metres per second
  // How far two boxes may overlap on the ground, as a fraction of the narrower one's width: 0 none, 1 any.
  float overlap = 0.0f;
  // Warm-up steps drawn per cloud: some are still forming, some formed, some older.
  uint32_t warmUpMin = 20, warmUpMax = 90;
  CloudDesc cloud;  // the template: rule, probabilities, shape, steps per second, optics
  // Simulations the clouds share (Context::addInstance): 0, one each; else cloud i shows simulation i % simulations.
  uint32_t simulations = 0;
  // Each cloud turned by a random number of quarter turns and mirrored at random (Placement::quarterTurns,
  // mirrored), so that clouds sharing a simulation look different. The positions do not change.
  bool randomOrientation = false;
};

// Places field.count clouds; fails (naming the limit) when the area cannot hold
// them with the overlap allowed, or when a range is empty or out of bounds.
// The same field always gives the same clouds.
// `densityOf`, when given, says for each cloud which cloud's simulation it shows (its own index when it has one).
VKCLOUDS_API Error generateField(const CloudField& field, std::vector<CloudDesc>& clouds,
                                 std::vector<uint32_t>* densityOf = nullptr);

}  // namespace vkclouds
