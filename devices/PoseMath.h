#pragma once
// The few vector and quaternion operations the mixer needs on top of sim/streams/Pose.h (quaternions are
// x, y, z, w like sim::Quat; the math is GLM's, through sim/streams/PoseGlm.h).
#include <cmath>

#include "sim/streams/Pose.h"
#include "sim/streams/PoseGlm.h"

namespace fivrs::devices {

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

inline sim::Quat quatMultiply(const sim::Quat& a, const sim::Quat& b) {
  return sim::fromGlm(sim::toGlm(a) * sim::toGlm(b));
}
inline sim::Quat quatConjugate(const sim::Quat& q) { return sim::fromGlm(glm::conjugate(sim::toGlm(q))); }
inline sim::Quat quatNormalized(const sim::Quat& q) {
  const glm::dquat g = sim::toGlm(q);
  const double n = glm::length(g);
  if (!(n > 1e-12) || !std::isfinite(n)) return {0, 0, 0, 1};
  return sim::fromGlm(g / n);
}
// The rotation vector (axis times angle, radians, the shorter way round) of a unit quaternion.
inline Vec3 quatToRotationVector(const sim::Quat& q) {
  glm::dquat g = glm::normalize(sim::toGlm(q));
  if (g.w < 0) g = -g;
  const double s = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
  if (s < 1e-15) return {0, 0, 0};
  const double angle = 2.0 * std::atan2(s, g.w);
  return {g.x / s * angle, g.y / s * angle, g.z / s * angle};
}
// The rotation by |v| radians about v.
inline sim::Quat quatFromRotationVector(const Vec3& v) {
  const glm::dvec3 g = sim::toGlm(v);
  const double angle = glm::length(g);
  if (angle < 1e-15) return {0, 0, 0, 1};
  return sim::fromGlm(glm::angleAxis(angle, g / angle));
}

}  // namespace fivrs::devices
