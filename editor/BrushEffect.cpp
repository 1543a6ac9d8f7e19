#include "BrushEffect.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fivrs::editor {

namespace {

// Sets on = value for every voxel of the sphere in `mask`.
void stampSphere(BinaryMask& mask, const Vec3& centre, double radius, bool value) {
  const ImageGeometry& g = mask.geometry();
  const Vec3 c = g.physicalToIndex(centre);
  // Index half-extent per axis: for an orthonormal direction a point r mm away moves at most
  // r / spacing along each index axis.
  Index3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double half = radius / g.spacing[a];
    lo[a] = std::max(0, static_cast<int>(std::floor(c[a] - half)));
    hi[a] = std::min(g.dims[a] - 1, static_cast<int>(std::ceil(c[a] + half)));
  }
  bool any = false;
  const double r2 = radius * radius;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const Vec3 p = g.indexToPhysical({double(i), double(j), double(k)});
        const double d2 = (p[0] - centre[0]) * (p[0] - centre[0]) + (p[1] - centre[1]) * (p[1] - centre[1]) +
                          (p[2] - centre[2]) * (p[2] - centre[2]);
        if (d2 <= r2) {
          mask.set(i, j, k, value);
          any = true;
        }
      }
  if (!any) {
    const Index3 n = g.physicalToNearestIndex(centre);
    if (g.contains(n)) mask.set(n[0], n[1], n[2], value);
  }
}

}  // namespace

BrushEffect::BrushEffect(BrushMode mode, std::vector<Vec3> pointsLps, double diameterMm)
    : mode_(mode), points_(std::move(pointsLps)), diameter_(diameterMm) {
  if (!(diameterMm > 0) || !std::isfinite(diameterMm))
    throw std::invalid_argument("the brush diameter must be a size in mm above 0");
}

std::string BrushEffect::describe() const {
  std::ostringstream s;
  s << (mode_ == BrushMode::Paint ? "paint " : "erase ") << diameter_ << " mm";
  return s.str();
}

EffectResult BrushEffect::apply(const EffectInput& input, const Progress& progress) const {
  EffectResult out{input.segment, {}};
  for (std::size_t p = 0; p < points_.size(); ++p) {
    stampSphere(out.segment, points_[p], diameter_ / 2, mode_ == BrushMode::Paint);
    progress.set(double(p + 1) / double(points_.size()));
  }
  return out;
}

BinaryMask sphereMask(const ImageGeometry& g, const Vec3& centreLps, double diameterMm) {
  BinaryMask m(g);
  stampSphere(m, centreLps, diameterMm / 2, true);
  return m;
}

}  // namespace fivrs::editor
