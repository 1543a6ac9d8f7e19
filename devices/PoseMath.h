#pragma once
// The few vector and quaternion operations the mixer needs on top of sim/Pose.h (quaternions are
// x, y, z, w like sim::Quat).
#include <cmath>

#include "sim/streams/Pose.h"

namespace fivrs::devices {

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

inline sim::Quat quatMultiply(const sim::Quat& a, const sim::Quat& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
          a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
          a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}
inline sim::Quat quatConjugate(const sim::Quat& q) { return {-q[0], -q[1], -q[2], q[3]}; }
inline sim::Quat quatNormalized(const sim::Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 1e-12) || !std::isfinite(n)) return {0, 0, 0, 1};
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}
// The rotation by |v| radians about v.
inline sim::Quat quatFromRotationVector(const Vec3& v) {
  const double angle = norm(v);
  if (angle < 1e-15) return {0, 0, 0, 1};
  const double s = std::sin(0.5 * angle) / angle;
  return {v[0] * s, v[1] * s, v[2] * s, std::cos(0.5 * angle)};
}

}  // namespace fivrs::devices
