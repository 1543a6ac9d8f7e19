#include "ShaftCollision.h"

#include <cmath>

namespace fivrs::sim {

ShaftCollision::ShaftCollision(const MaterialGrid& grid, const DrillParameters& params) : grid_(grid) {
  setParameters(params);
}

void ShaftCollision::setParameters(const DrillParameters& params) {
  params_ = params;
  ball_.clear();
  const Vec3& s = grid_.spacing();
  // Voxels whose surface (half a voxel before the centre) can reach into the sphere, plus the
  // distance from any point to its nearest voxel centre.
  const double reach = params_.shaftRadiusMm + 0.5 * grid_.rampWidthMm() +
                       0.5 * std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = int(std::ceil(reach / s[a]));
  for (int k = -n[2]; k <= n[2]; ++k)
    for (int j = -n[1]; j <= n[1]; ++j)
      for (int i = -n[0]; i <= n[0]; ++i) {
        const double x = i * s[0], y = j * s[1], z = k * s[2];
        if (x * x + y * y + z * z <= reach * reach)
          ball_.push_back({i, j, k, x, y, z});
      }
}

ShaftContact ShaftCollision::evaluate(const Vec3& p, const Vec3& axis, double burrRadiusMm) const {
  ShaftContact out;
  const Vec3& s = grid_.spacing();
  const Index3& dims = grid_.dims();
  const uint8_t* occ = grid_.occupancy();
  const double rs = params_.shaftRadiusMm;
  const double w = grid_.rampWidthMm();
  for (int q = 0; q < params_.shaftSpheres; ++q) {
    // The first sphere touches the burr; the rest follow at the spacing.
    const double along = burrRadiusMm + rs + q * params_.shaftSpacingMm;
    const Vec3 c{p[0] + axis[0] * along, p[1] + axis[1] * along, p[2] + axis[2] * along};
    const Index3 b{int(std::lround(c[0] / s[0])), int(std::lround(c[1] / s[1])), int(std::lround(c[2] / s[2]))};
    const int reach = int(std::ceil((rs + w) / std::min({s[0], s[1], s[2]}))) + 1;
    if (grid_.brickBoxEmpty({b[0] - reach, b[1] - reach, b[2] - reach}, {b[0] + reach, b[1] + reach, b[2] + reach}))
      continue;
    double depth = 0.0;
    Vec3 normal{0, 0, 0};
    for (const Offset& o : ball_) {
      const int i = b[0] + o.di, j = b[1] + o.dj, k = b[2] + o.dk;
      if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2]) continue;
      if (occ[grid_.geometry().linearIndex(i, j, k)] < MaterialGrid::kSolidThreshold) continue;
      const double x = i * s[0] - c[0], y = j * s[1] - c[1], z = k * s[2] - c[2];
      const double d = std::sqrt(x * x + y * y + z * z);
      // A solid voxel's surface lies half a voxel in front of its centre.
      const double pen = rs + 0.5 * w - d;
      if (pen <= 0) continue;
      depth = std::max(depth, pen);
      const double inv = pen / std::max(d, 1e-9);
      normal = {normal[0] - x * inv, normal[1] - y * inv, normal[2] - z * inv};
    }
    const double nl = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (depth <= 0 || nl < 1e-12) continue;
    const double f = params_.shaftStiffnessNPerMm * depth;
    const Vec3 F{normal[0] / nl * f, normal[1] / nl * f, normal[2] / nl * f};
    out.force = {out.force[0] + F[0], out.force[1] + F[1], out.force[2] + F[2]};
    // torque = r x F with r in metres (mm / 1000)
    const Vec3 r{(c[0] - p[0]) * 1e-3, (c[1] - p[1]) * 1e-3, (c[2] - p[2]) * 1e-3};
    out.torque = {out.torque[0] + r[1] * F[2] - r[2] * F[1], out.torque[1] + r[2] * F[0] - r[0] * F[2],
                  out.torque[2] + r[0] * F[1] - r[1] * F[0]};
    ++out.spheresInContact;
    out.maxDepthMm = std::max(out.maxDepthMm, depth);
  }
  return out;
}

}  // namespace fivrs::sim
