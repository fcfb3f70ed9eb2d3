// vkclouds::generateField: dart throwing of boxes on the ground with a
// portable random sequence (splitmix64), so a field is the same on every
// platform and standard library.
#include "vkclouds/cloud_field.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "engine/core/input_error.h"
#include "modules/clouds/api/api_errors.h"

namespace vkclouds {
namespace {

class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  double uniform() {  // [0, 1)
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  float between(float lo, float hi) { return static_cast<float>(lo + (hi - lo) * uniform()); }

 private:
  uint64_t state_;
};

void check(bool ok, const std::string& what) {
  if (!ok) throw engine::InputError("cloud field: " + what);
}

bool finite(float v) { return std::isfinite(v); }

void validate(const CloudField& f) {
  check(f.count >= 1 && f.count <= kMaxFieldClouds,
        "count must be 1 to " + std::to_string(kMaxFieldClouds) + ", got " + std::to_string(f.count));
  check(finite(f.areaCenterX) && finite(f.areaCenterZ) && std::abs(f.areaCenterX) <= 1e7f && std::abs(f.areaCenterZ) <= 1e7f,
        "the area's centre must be finite and within 1e7 m");
  check(f.areaSizeX > 0.0f && f.areaSizeZ > 0.0f && f.areaSizeX <= 1e7f && f.areaSizeZ <= 1e7f,
        "the area's size must be in (0, 1e7] m");
  check(finite(f.altitudeMin) && finite(f.altitudeMax) && f.altitudeMin <= f.altitudeMax && std::abs(f.altitudeMin) <= 1e6f &&
            std::abs(f.altitudeMax) <= 1e6f,
        "the altitude range must be finite, within 1e6 m, lowest first");
  const float lo[] = {f.sizeMin.x, f.sizeMin.y, f.sizeMin.z}, hi[] = {f.sizeMax.x, f.sizeMax.y, f.sizeMax.z};
  for (int i = 0; i < 3; ++i)
    check(lo[i] > 0.0f && lo[i] <= hi[i] && hi[i] <= 1e6f, "box sizes must be in (0, 1e6] m, size_min <= size_max on each axis");
  check(f.gridMin >= 8 && f.gridMin <= f.gridMax && f.gridMax <= 512, "grid cells must be 8 to 512, smallest first");
  check(finite(f.wind.x) && finite(f.wind.y) && finite(f.wind.z) && std::abs(f.wind.x) <= 1e4f && std::abs(f.wind.y) <= 1e4f &&
            std::abs(f.wind.z) <= 1e4f,
        "the wind must be finite and within 1e4 m/s");
  check(f.overlap >= 0.0f && f.overlap <= 1.0f, "overlap must be in [0, 1]");
  check(f.warmUpMin <= f.warmUpMax && f.warmUpMax <= 100000, "warm-up steps must be 0 to 100000, fewest first");
  check(f.simulations <= f.count, "simulations must be 0 (one a cloud) to count (" + std::to_string(f.count) + "), got " +
                                      std::to_string(f.simulations));
}

struct Footprint {
  float x, z, halfX, halfZ;
};

// Whether two footprints overlap by more than `overlap` of the narrower one's width on both axes.
bool tooClose(const Footprint& a, const Footprint& b, float overlap) {
  const float allowX = 2.0f * std::min(a.halfX, b.halfX) * overlap, allowZ = 2.0f * std::min(a.halfZ, b.halfZ) * overlap;
  const float depthX = a.halfX + b.halfX - std::abs(a.x - b.x), depthZ = a.halfZ + b.halfZ - std::abs(a.z - b.z);
  return overlap < 1.0f && depthX > allowX && depthZ > allowZ;
}

uint32_t cells(float side, float longest, uint32_t longestCells) {
  return std::max(8u, static_cast<uint32_t>(std::lround(static_cast<double>(longestCells) * side / longest)));
}

}  // namespace

Error generateField(const CloudField& field, std::vector<CloudDesc>& clouds, std::vector<uint32_t>* densityOf) {
  return clouds::api::guarded("vkclouds::generateField", [&] {
    validate(field);
    Random random(field.seed * 0x2545f4914f6cdd1dull + 1);
    Random turns(field.seed * 0x2545f4914f6cdd1dull + 2);  // a sequence of its own: orientation leaves positions alone
    std::vector<Footprint> placed;
    std::vector<CloudDesc> result;
    const uint32_t attempts = 200 * field.count;
    for (uint32_t attempt = 0; attempt < attempts && result.size() < field.count; ++attempt) {
      const auto scale = static_cast<float>(random.uniform());
      const Vec3 size{field.sizeMin.x + (field.sizeMax.x - field.sizeMin.x) * scale,
                      field.sizeMin.y + (field.sizeMax.y - field.sizeMin.y) * scale,
                      field.sizeMin.z + (field.sizeMax.z - field.sizeMin.z) * scale};
      const Footprint candidate{field.areaCenterX + field.areaSizeX * (static_cast<float>(random.uniform()) - 0.5f),
                                field.areaCenterZ + field.areaSizeZ * (static_cast<float>(random.uniform()) - 0.5f),
                                0.5f * size.x, 0.5f * size.z};
      const float bottom = random.between(field.altitudeMin, field.altitudeMax);
      const double age = random.uniform();
      if (std::any_of(placed.begin(), placed.end(), [&](const Footprint& p) { return tooClose(p, candidate, field.overlap); }))
        continue;
      placed.push_back(candidate);

      CloudDesc cloud = field.cloud;
      cloud.isStatic = false;
      cloud.placement.center = {candidate.x, bottom + 0.5f * size.y, candidate.z};
      cloud.placement.size = size;
      cloud.placement.velocity = field.wind;
      if (field.randomOrientation) {
        const auto orientation = static_cast<uint32_t>(turns.uniform() * 8.0);
        cloud.placement.quarterTurns = orientation & 3u;
        cloud.placement.mirrored = orientation >= 4u;
      }
      const float longest = std::max({size.x, size.y, size.z});
      const auto longestCells =
          static_cast<uint32_t>(std::lround(field.gridMin + (field.gridMax - field.gridMin) * static_cast<double>(scale)));
      Simulation& s = cloud.simulation;
      s.gridX = cells(size.x, longest, longestCells);
      s.gridY = cells(size.y, longest, longestCells);
      s.gridZ = cells(size.z, longest, longestCells);
      if (cloud.placement.quarterTurns % 2 == 1) std::swap(s.gridX, s.gridZ);  // the density's x lies along the world's z
      s.seed = field.cloud.simulation.seed + static_cast<uint32_t>(result.size()) * 7919u;
      s.warmUpSteps = field.warmUpMin + static_cast<uint32_t>(std::lround((field.warmUpMax - field.warmUpMin) * age));
      result.push_back(cloud);
    }
    if (result.size() < field.count)
      throw engine::InputError("cloud field: only " + std::to_string(result.size()) + " of " + std::to_string(field.count) +
                               " clouds fit the " + std::to_string(static_cast<int>(field.areaSizeX)) + " x " +
                               std::to_string(static_cast<int>(field.areaSizeZ)) + " m area with overlap " +
                               std::to_string(field.overlap) + " (" + std::to_string(attempts) +
                               " tries): enlarge the area, shrink the boxes or allow more overlap");
    clouds = std::move(result);
    if (densityOf == nullptr) return;
    densityOf->clear();
    for (uint32_t i = 0; i < clouds.size(); ++i) densityOf->push_back(field.simulations == 0 ? i : i % field.simulations);
  });
}

}  // namespace vkclouds
