#pragma once
// The workspace mapping of a haptic device: its own frame (the vendor's axes, mm) into the
// patient's (LPS mm), p' = R (scale p) + offset, q' = R q; the simulation's force (patient frame)
// goes back to the device by R^-1. The force is not scaled: a scale below 1 gives finer motion and
// feels softer by the same factor, which is what the stiffness limit expects. Clutching (indexing)
// is the GoalTracker's: while the clutch is held the goal stays, and on release the offset is
// re-computed so the drill continues from where it was. Pure math, no Qt.
#include "DeviceTypes.h"

namespace fivrs::devices {

struct HapticWorkspace {
  double scale = 1.0;
  Vec3 offsetMm{0, 0, 0};
  Quat rotation{0, 0, 0, 1};  // device frame -> patient frame

  Pose toPatient(const Pose& devicePose) const;
  // A force in the patient frame as the device must render it (its own axes).
  Vec3 forceToDevice(const Vec3& patientForceN) const;
  // Finite numbers, a positive scale and a rotation that can be normalised.
  bool isValid() const;
  bool operator==(const HapticWorkspace& o) const {
    return scale == o.scale && offsetMm == o.offsetMm && rotation == o.rotation;
  }
};

Pose mapToAnatomy(const Pose& devicePose, const HapticWorkspace& workspace);

// The device frames the back-ends report in, each with a default rotation that puts the device's
// "up" on superior, its "right" on the patient's left (+x) and "towards the user" on anterior:
// the surgeon facing the patient across the table. The Devices settings override it.
enum class HapticFrame {
  Patient,         // already LPS (the simulated stylus)
  OpenHaptics,     // x right, y up, z towards the user (3D Systems Touch / Phantom)
  ForceDimension,  // x towards the user, y right, z up (omega, delta, sigma, Falcon via DHD)
};
HapticWorkspace defaultWorkspace(HapticFrame frame);

}  // namespace fivrs::devices
