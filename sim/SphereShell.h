#pragma once
// The voxel offsets around a sphere's centre whose distance lies in a band [inner, outer] mm:
// the only voxels a moving burr can newly touch, precomputed once per burr size so each haptic
// tick walks a list instead of a box (36k offsets instead of 240k for 6 mm at 0.1 mm voxels).
// They are ordered by distance from the centre, so the cut can go nearest first by walking the
// list, and stop and resume anywhere.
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
  SphereShell() = default;
  SphereShell(const Vec3& spacing, const Index3& dims, double innerMm, double outerMm);

  const std::vector<ShellOffset>& offsets() const { return offsets_; }
  // Largest |di|, |dj|, |dk| of any offset: a centre voxel this far from every face needs no
  // bounds checks.
  const Index3& reach() const { return reach_; }
  double innerMm() const { return inner_; }
  double outerMm() const { return outer_; }

 private:
  std::vector<ShellOffset> offsets_;
  Index3 reach_{0, 0, 0};
  double inner_ = 0, outer_ = 0;
};

}  // namespace fivrs::sim
