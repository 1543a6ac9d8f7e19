#pragma once
// Where the drill is asked to be: integrates 6D velocities (keyboard, SpaceMouse) or follows a
// haptic device's absolute pose through the workspace transform, with a clutch that holds the
// goal while the hand repositions. Pure math, no Qt.
#include <optional>

#include "DeviceTypes.h"
#include "HapticWorkspace.h"

namespace fivrs::devices {

class GoalTracker {
 public:
  void setGoal(const Pose& goal);
  const Pose& goal() const { return goal_; }
  // Keeps the goal inside a box (LPS mm), e.g. the loaded anatomy plus a margin.
  void setBounds(const Vec3& lo, const Vec3& hi);
  void clearBounds() { bounds_.reset(); }
  // Rotation of the motion frame (x right, y up, z towards the viewer) into LPS.
  void setMotionFrame(const Quat& frame);
  const Quat& motionFrame() const { return frame_; }
  void setWorkspace(const HapticWorkspace& workspace);
  const HapticWorkspace& workspace() const { return workspace_; }

  // Velocity mode. Rotation turns the pose about its own position (the burr), so tilting the
  // axis never moves the tip. Non-finite input is ignored.
  void integrate(const Vec3& velocityMmPerS, const Vec3& angularRadPerS, double axialStepMm,
                 double dtS);
  // Absolute mode. While the clutch is held the goal stays; on release (and after a detach) the
  // device continues from the held goal instead of jumping back.
  void follow(const Pose& devicePose, bool clutch);
  // The absolute device went away: the next follow() re-anchors on the current goal.
  void detachAbsolute() { reanchor_ = true; }

 private:
  void clamp();

  Pose goal_;
  Quat frame_{0, 0, 0, 1};
  HapticWorkspace workspace_;
  std::optional<std::pair<Vec3, Vec3>> bounds_;
  Vec3 anchorOffset_{0, 0, 0};
  Quat anchorRotation_{0, 0, 0, 1};
  bool reanchor_ = false;
};

}  // namespace fivrs::devices
