#pragma once
// The initial alignment of an atlas, independent of how either image's index axes were laid out:
// the 48 signed axis permutations (24 rotations, and the same 24 mirrored, which is how an atlas
// of the other ear fits), each tried with the non-air centres of mass put together, scored by
// normalised cross-correlation at a coarse voxel size.
#include <array>
#include <string>
#include <vector>

#include "core/Volume.h"

namespace fivrs::autoseg {

// A signed permutation matrix M (row-major, entries -1, 0, 1): an offset d from the target's
// centre maps to the offset M d from the atlas's centre, in LPS mm.
struct AxisOrientation {
  std::array<int, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
  int determinant() const;
  bool mirrored() const { return determinant() < 0; }
  // Row by row, which target axis each atlas axis follows: "+x +y +z" is the identity,
  // "-y +x +z" means atlas x = -target y, atlas y = target x.
  std::string describe() const;
  bool operator==(const AxisOrientation& o) const { return m == o.m; }
};

// All 48, the identity first.
std::vector<AxisOrientation> allAxisOrientations();

struct OrientationScore {
  AxisOrientation orientation;
  double correlation = 0;
};

// Every orientation scored, best first. Both volumes are intensities in HU (air -1000); voxels
// above -500 HU count for the centres. `voxelMm` is the coarse voxel size they are compared at.
// Throws AutosegError when either is all air.
std::vector<OrientationScore> rankAxisOrientations(const Volume& target, const Volume& atlas, double voxelMm);

}  // namespace fivrs::autoseg
