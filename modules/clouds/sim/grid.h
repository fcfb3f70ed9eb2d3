#pragma once
// A simulation grid's size and how its bit-packed form is laid out.
// Engine axes: x lateral, y up, z downwind. The paper's (i, j, k) are our
// (x, z, y): its k is vertical (eq. 4 has k-2 but not k+2: clouds grow
// upward) and its j is the wind axis (eq. 5 has only j-1).
#include <cstddef>
#include <cstdint>
#include <string>

namespace clouds {

struct GridSize {
  uint32_t x = 64, y = 64, z = 64;

  std::size_t voxels() const { return std::size_t{x} * y * z; }
  // Linear voxel index, x fastest (the order of .npy dumps and of the random streams).
  uint32_t index(uint32_t vx, uint32_t vy, uint32_t vz) const { return (vz * y + vy) * x + vx; }
  // The extent along axis 0 (x), 1 (y) or 2 (z).
  uint32_t operator[](int axis) const { return axis == 0 ? x : axis == 1 ? y : z; }
  bool operator==(const GridSize&) const = default;
  std::string text() const { return std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z); }
};

// 32 voxels per word along x, 4 words (128 voxels) per group, rows padded to
// whole groups. Within a plane, groups are stored column by column: group gx
// of row r (r = z * Y + y) is uvec4 number gx * rowsPerPlane + r, so the GPU
// invocations that handle consecutive rows read consecutive memory. Each
// plane has one extra row (r = Y * Z) that stays zero: neighbours outside the
// grid read it, so the step needs no bounds checks on its loads.
struct BitLayout {
  uint32_t wordsPerRow = 0;    // padded to a multiple of 4
  uint32_t rowsPerPlane = 0;   // y * z + 1
  uint32_t wordsPerPlane = 0;  // wordsPerRow * rowsPerPlane
  uint32_t timerBits = 0;      // planes holding the extinction timer
  uint32_t planes = 0;         // 4 + timerBits

  static BitLayout of(const GridSize& size, uint32_t extinctionDelay);
  std::size_t words() const { return std::size_t{wordsPerPlane} * planes; }
  // Index within a plane of the word holding voxel x of row r.
  std::size_t wordIndex(uint32_t x, uint32_t row) const {
    return (std::size_t{x / 128} * rowsPerPlane + row) * 4 + (x / 32) % 4;
  }
  std::size_t bytes() const { return words() * 4; }
};

}  // namespace clouds
