#pragma once
// Positions in patient LPS millimetres and orientations as unit quaternions (x, y, z, w), the
// recording's layout. The drill's local +z axis points from the burr towards the handle. The
// quaternion math is GLM's (PoseGlm.h converts); fivrs-bench's pose_rotate_glm_vs_hand_ratio
// measures it against the hand-written formula it replaced.
#include <array>

#include "core/ImageGeometry.h"

namespace fivrs::sim {

using Quat = std::array<double, 4>;  // x, y, z, w

struct Pose {
  Vec3 position{0, 0, 0};
  Quat rotation{0, 0, 0, 1};

  // Unit vector from the tip towards the handle (the rotated local +z).
  Vec3 axis() const;
  // The rotation taking +z onto `axis` (normalised; a zero axis means +z).
  static Pose fromTipAndAxis(const Vec3& tip, const Vec3& axis);
  bool operator==(const Pose& o) const { return position == o.position && rotation == o.rotation; }
};

Vec3 rotate(const Quat& q, const Vec3& v);

}  // namespace fivrs::sim
