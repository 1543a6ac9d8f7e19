#include "Pose.h"

#include <cmath>

#include "PoseGlm.h"

namespace fivrs::sim {

Vec3 rotate(const Quat& q, const Vec3& v) { return fromGlm(toGlm(q) * toGlm(v)); }

Vec3 Pose::axis() const { return rotate(rotation, {0, 0, 1}); }

Pose Pose::fromTipAndAxis(const Vec3& tip, const Vec3& axisIn) {
  Pose pose;
  pose.position = tip;
  const glm::dvec3 in = toGlm(axisIn);
  const double n = glm::length(in);
  if (n < 1e-12) return pose;
  const glm::dvec3 a = in / n;
  if (a.z < -1 + 1e-12) {
    pose.rotation = {1, 0, 0, 0};  // half turn about x
    return pose;
  }
  // Shortest arc from +z to a: q = (1 + z.a, z x a), normalised.
  pose.rotation = fromGlm(glm::normalize(glm::dquat(1.0 + a.z, glm::cross(glm::dvec3(0, 0, 1), a))));
  return pose;
}

}  // namespace fivrs::sim
