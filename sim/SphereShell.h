#pragma once
// The voxel offsets around a sphere's centre whose distance lies in a band [inner, outer] mm:
// the only voxels a moving burr can newly touch, precomputed once per burr size so each haptic
// tick walks a list instead of a box (36k offsets instead of 240k for 6 mm at 0.1 mm voxels).
// The offsets are grouped by direction (a cube map of 6 x 4 x 4 cells), so a step in direction u
// visits only the cells that can face it: the half of the shell ahead of the burr.
#include <array>
#include <cstdint>
#include <vector>

#include "core/ImageGeometry.h"

namespace fivrs::sim {

struct ShellOffset {
  int64_t linear = 0;         // offset of the linear voxel index
  float x = 0, y = 0, z = 0;  // offset in grid-frame mm
  int16_t di = 0, dj = 0, dk = 0;
};

class SphereShell {
 public:
  static constexpr int kCells = 4;               // per cube face and axis
  static constexpr int kBins = 6 * kCells * kCells;

  SphereShell() = default;
  // `slackMm`: how far a visited voxel's direction may lie behind the half-space of a query
  // direction (the distance from the sphere's centre to its nearest voxel centre, plus half a step).
  SphereShell(const Vec3& spacing, const Index3& dims, double innerMm, double outerMm, double slackMm);

  const std::vector<ShellOffset>& offsets() const { return offsets_; }
  // Largest |di|, |dj|, |dk| of any offset: a centre voxel this far from every face needs no
  // bounds checks.
  const Index3& reach() const { return reach_; }
  double innerMm() const { return inner_; }
  double outerMm() const { return outer_; }

  // [begin, end) ranges of offsets() that can lie ahead of unit direction u (all, if u is null).
  // Returns the number of ranges written into `ranges` (at most kBins).
  int rangesAhead(const Vec3* u, std::array<std::pair<uint32_t, uint32_t>, kBins>& ranges) const;

 private:
  std::vector<ShellOffset> offsets_;
  std::array<uint32_t, kBins + 1> binStart_{};
  std::array<Vec3, kBins> binAxis_{};
  std::array<double, kBins> binCosLimit_{};  // visit the bin when dot(axis, u) > this
  Index3 reach_{0, 0, 0};
  double inner_ = 0, outer_ = 0;
};

}  // namespace fivrs::sim
