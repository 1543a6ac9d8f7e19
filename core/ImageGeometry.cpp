#include "ImageGeometry.h"

#include <cmath>

namespace fivrs {

Vec3 ImageGeometry::indexToPhysical(const Vec3& ijk) const {
  Vec3 out = origin;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[r] += direction[r * 3 + c] * spacing[c] * ijk[c];
  return out;
}

Vec3 ImageGeometry::physicalToIndex(const Vec3& lps) const {
  // direction is orthonormal for every format we read, so its inverse is its transpose.
  Vec3 d{lps[0] - origin[0], lps[1] - origin[1], lps[2] - origin[2]};
  Vec3 out{0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    double s = 0;
    for (int r = 0; r < 3; ++r) s += direction[r * 3 + c] * d[r];
    out[c] = s / spacing[c];
  }
  return out;
}

Index3 ImageGeometry::physicalToNearestIndex(const Vec3& lps) const {
  Vec3 f = physicalToIndex(lps);
  return {static_cast<int>(std::lround(f[0])), static_cast<int>(std::lround(f[1])),
          static_cast<int>(std::lround(f[2]))};
}

Vec3 ImageGeometry::center() const {
  return indexToPhysical({(dims[0] - 1) * 0.5, (dims[1] - 1) * 0.5, (dims[2] - 1) * 0.5});
}

bool ImageGeometry::sameGrid(const ImageGeometry& o, double tol) const {
  if (dims != o.dims) return false;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(spacing[a] - o.spacing[a]) > tol || std::abs(origin[a] - o.origin[a]) > tol)
      return false;
  }
  for (int e = 0; e < 9; ++e)
    if (std::abs(direction[e] - o.direction[e]) > tol) return false;
  return true;
}

}  // namespace fivrs
