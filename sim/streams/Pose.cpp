#include "Pose.h"

#include <cmath>

namespace fivrs::sim {

Vec3 rotate(const Quat& q, const Vec3& v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u = (x, y, z)
  const double ux = q[0], uy = q[1], uz = q[2], w = q[3];
  const double cx = uy * v[2] - uz * v[1], cy = uz * v[0] - ux * v[2], cz = ux * v[1] - uy * v[0];
  const double ccx = uy * cz - uz * cy, ccy = uz * cx - ux * cz, ccz = ux * cy - uy * cx;
  return {v[0] + 2 * (w * cx + ccx), v[1] + 2 * (w * cy + ccy), v[2] + 2 * (w * cz + ccz)};
}

Vec3 Pose::axis() const { return rotate(rotation, {0, 0, 1}); }

Pose Pose::fromTipAndAxis(const Vec3& tip, const Vec3& axisIn) {
  Pose pose;
  pose.position = tip;
  const double n = std::sqrt(axisIn[0] * axisIn[0] + axisIn[1] * axisIn[1] + axisIn[2] * axisIn[2]);
  if (n < 1e-12) return pose;
  const Vec3 a{axisIn[0] / n, axisIn[1] / n, axisIn[2] / n};
  // Shortest arc from +z to a: q = (z x a, 1 + z.a), normalised.
  const double dot = a[2];
  if (dot < -1 + 1e-12) {
    pose.rotation = {1, 0, 0, 0};  // half turn about x
    return pose;
  }
  Quat q{-a[1], a[0], 0.0, 1.0 + dot};
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= qn;
  pose.rotation = q;
  return pose;
}

}  // namespace fivrs::sim
