#pragma once
// Pose.h's vectors and quaternions as GLM's, for the math (GLM orders a quaternion's constructor
// w first; Quat, the recording's layout, is x, y, z, w).
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "Pose.h"

namespace fivrs::sim {

inline glm::dquat toGlm(const Quat& q) { return glm::dquat(q[3], q[0], q[1], q[2]); }
inline glm::dvec3 toGlm(const Vec3& v) { return glm::dvec3(v[0], v[1], v[2]); }
inline Quat fromGlm(const glm::dquat& q) { return {q.x, q.y, q.z, q.w}; }
inline Vec3 fromGlm(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

}  // namespace fivrs::sim
