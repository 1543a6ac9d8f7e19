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

void HapticDevice::setForce(const Vec3& forceN) { applyForce(clampForce(forceN, maxForceN())); }

}  // namespace fivrs::devices
