#include "GoalTracker.h"

#include <algorithm>
#include <cmath>

#include "PoseMath.h"

namespace fivrs::devices {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
bool finite(const Quat& q) { return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]) && std::isfinite(q[3]); }

}  // namespace

void GoalTracker::setGoal(const Pose& goal) {
  if (!finite(goal.position) || !finite(goal.rotation)) return;
  goal_ = goal;
  goal_.rotation = quatNormalized(goal.rotation);
  clamp();
}

void GoalTracker::setBounds(const Vec3& lo, const Vec3& hi) {
  bounds_ = std::make_pair(lo, hi);
  clamp();
}

void GoalTracker::setMotionFrame(const Quat& frame) {
  if (finite(frame)) frame_ = quatNormalized(frame);
}

void GoalTracker::setWorkspace(const HapticWorkspace& workspace) {
  workspace_ = workspace;
  workspace_.rotation = quatNormalized(workspace.rotation);
  // A new mapping is a new absolute reference: drop the clutch offsets.
  anchorOffset_ = {0, 0, 0};
  anchorRotation_ = {0, 0, 0, 1};
  reanchor_ = false;
}

void GoalTracker::integrate(const Vec3& v, const Vec3& w, double axialStepMm, double dtS) {
  if (!finite(v) || !finite(w) || !std::isfinite(axialStepMm) || !std::isfinite(dtS) || dtS < 0) return;
  goal_.position = add(goal_.position, scale(sim::rotate(frame_, v), dtS));
  goal_.rotation = quatNormalized(quatMultiply(quatFromRotationVector(scale(sim::rotate(frame_, w), dtS)),
                                               goal_.rotation));
  // The axis points from the burr to the handle: advancing the burr is along -axis.
  goal_.position = add(goal_.position, scale(goal_.axis(), -axialStepMm));
  clamp();
}

void GoalTracker::follow(const Pose& devicePose, bool clutch) {
  if (!finite(devicePose.position) || !finite(devicePose.rotation)) return;
  if (clutch) {
    reanchor_ = true;
    return;
  }
  const Pose mapped = mapToAnatomy(devicePose, workspace_);
  if (reanchor_) {
    anchorOffset_ = sub(goal_.position, mapped.position);
    anchorRotation_ = quatNormalized(quatMultiply(goal_.rotation, quatConjugate(mapped.rotation)));
    reanchor_ = false;
  }
  goal_.position = add(mapped.position, anchorOffset_);
  goal_.rotation = quatNormalized(quatMultiply(anchorRotation_, mapped.rotation));
  clamp();
}

void GoalTracker::clamp() {
  if (!bounds_) return;
  for (int a = 0; a < 3; ++a)
    goal_.position[a] = std::clamp(goal_.position[a], std::min(bounds_->first[a], bounds_->second[a]),
                                   std::max(bounds_->first[a], bounds_->second[a]));
}

}  // namespace fivrs::devices
