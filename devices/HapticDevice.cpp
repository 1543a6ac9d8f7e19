#include "HapticDevice.h"

#include <cmath>

#include "PoseMath.h"

namespace fivrs::devices {

HapticDevice::HapticDevice(const QString& id, const QString& name, QObject* parent)
    : InputDevice(id, name, DeviceKind::HapticDevice, kAbsolutePose | kClutch, parent) {}

Vec3 HapticDevice::clampForce(const Vec3& f, double maxN) {
  const double n = norm(f);
  if (!std::isfinite(n) || !(maxN > 0)) return {0, 0, 0};
  return n > maxN ? scale(f, maxN / n) : f;
}

void HapticDevice::setWorkspaceRotation(const Quat& deviceToPatient) {
  rotation_.write(quatNormalized(deviceToPatient));
}

void HapticDevice::setForce(const Vec3& forceN) {
  // The inverse rotation of a unit quaternion is its conjugate.
  const Vec3 inDeviceFrame = sim::rotate(quatConjugate(rotation_.read()), forceN);
  applyForce(clampForce(inDeviceFrame, maxForceN()));
}

}  // namespace fivrs::devices
