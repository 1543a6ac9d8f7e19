#include "HapticWorkspace.h"

#include <cmath>

#include "PoseMath.h"

namespace fivrs::devices {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// The rotation by `degrees` about a coordinate axis (0 x, 1 y, 2 z).
Quat axisRotation(int axis, double degrees) {
  Vec3 v{0, 0, 0};
  v[std::size_t(axis)] = degrees * M_PI / 180.0;
  return quatFromRotationVector(v);
}

}  // namespace

Pose HapticWorkspace::toPatient(const Pose& devicePose) const {
  Pose out;
  out.position = add(sim::rotate(rotation, devices::scale(devicePose.position, scale)), offsetMm);
  out.rotation = quatNormalized(quatMultiply(rotation, devicePose.rotation));
  return out;
}

Vec3 HapticWorkspace::forceToDevice(const Vec3& patientForceN) const {
  return sim::rotate(quatConjugate(quatNormalized(rotation)), patientForceN);
}

bool HapticWorkspace::isValid() const {
  const double n = std::sqrt(rotation[0] * rotation[0] + rotation[1] * rotation[1] + rotation[2] * rotation[2] +
                             rotation[3] * rotation[3]);
  return std::isfinite(scale) && scale > 0 && finite(offsetMm) && std::isfinite(n) && n > 1e-9;
}

Pose mapToAnatomy(const Pose& devicePose, const HapticWorkspace& workspace) { return workspace.toPatient(devicePose); }

HapticWorkspace defaultWorkspace(HapticFrame frame) {
  HapticWorkspace w;
  switch (frame) {
    case HapticFrame::Patient: break;
    // x stays x, y (up) -> z (superior), z (towards the user) -> -y (anterior): +90 degrees about x.
    case HapticFrame::OpenHaptics: w.rotation = axisRotation(0, 90.0); break;
    // x (towards the user) -> -y, y (right) -> x, z (up) -> z: -90 degrees about z.
    case HapticFrame::ForceDimension: w.rotation = axisRotation(2, -90.0); break;
  }
  return w;
}

}  // namespace fivrs::devices
