#include "HapticServoDevice.h"

#include <cmath>

#include "PoseMath.h"

namespace fivrs::devices {

HapticServoDevice::HapticServoDevice(const QString& id, const QString& name, QObject* parent)
    : HapticDevice(id, name, parent) {}

QString HapticServoDevice::faultMessage(HapticFault fault, const QString& vendorDetail) {
  QString what;
  switch (fault) {
    case HapticFault::CommunicationLost:
      what = tr("Communication with the haptic device was lost. Check its cable and power supply (and the "
                "vendor's service); the device is opened again automatically once it answers.");
      break;
    case HapticFault::OverTemperature:
      what = tr("The haptic device's motors are too warm and it turned its forces off. Let it cool down for a "
                "few minutes, then drill again; lighter pressure keeps it cooler.");
      break;
    case HapticFault::NotCalibrated:
      what = tr("The haptic device is not calibrated. Put the stylus in its inkwell (Touch) or run the "
                "vendor's calibration (Touch Setup, or Force Dimension's initialisation), then drill again.");
      break;
    case HapticFault::DeviceFault:
      what = tr("The haptic device reported a fault and stopped its forces. Switch it off and on again; if it "
                "happens again, run the vendor's diagnostic tool.");
      break;
    case HapticFault::Other:
      what = tr("The haptic device reported an error. Unplug and replug it; if it happens again, run the "
                "vendor's diagnostic tool.");
      break;
  }
  return vendorDetail.isEmpty() ? what : QStringLiteral("%1 (%2)").arg(what, vendorDetail);
}

bool HapticServoDevice::open(QString* error) {
  closeDevice();
  opened_ = false;
  resetExchange();
  QString why;
  if (!openDevice(&why)) {
    closeDevice();
    setConnection(ConnectionState::Disconnected, why);
    if (error) *error = why;
    return false;
  }
  opened_ = true;
  sinceSample_.start();
  setConnection(ConnectionState::Connected);
  return true;
}

void HapticServoDevice::resetExchange() {
  faultState_.store(kNoFault, std::memory_order_release);
  faultText_.clear();
  openedAt_.store(std::chrono::steady_clock::now().time_since_epoch().count(), std::memory_order_release);
  buttons_ = 0;
}

void HapticServoDevice::setLimits(double maxForceN, double maxStiffnessNPerMm) {
  maxForceN_ = std::isfinite(maxForceN) && maxForceN > 0 ? maxForceN : 0.0;
  maxStiffness_ = std::isfinite(maxStiffnessNPerMm) && maxStiffnessNPerMm > 0 ? maxStiffnessNPerMm : 0.0;
}

void HapticServoDevice::poll() {
  if (!opened_) return;
  if (faultState_.load(std::memory_order_acquire) == kFaultReady) {
    const QString message = faultText_;
    closeDevice();
    opened_ = false;
    setConnection(ConnectionState::Error, message);
    return;
  }
  bool fresh = false;
  const Sample& s = samples_.read(&fresh);
  if (fresh) {
    sinceSample_.restart();
    buttons_ = s.buttons;
    mutableInput().pose = s.pose;
    mutableInput().clutch = (s.buttons & clutchMask_) != 0;
    mutableInput().camera = (s.buttons & cameraMask_) != 0;
  } else if (stallTimeoutMs_ > 0 && sinceSample_.elapsed() > stallTimeoutMs_) {
    closeDevice();
    opened_ = false;
    setConnection(ConnectionState::Error,
                  faultMessage(HapticFault::CommunicationLost,
                               tr("no position from the device for %1 ms").arg(sinceSample_.elapsed())));
  }
}

bool HapticServoDevice::reconnect(const QString&) {
  if (isConnected()) return true;
  return open();
}

void HapticServoDevice::markDisconnected(const QString& reason) {
  closeDevice();
  opened_ = false;
  setConnection(ConnectionState::Disconnected, reason);
}

QString HapticServoDevice::detail() const {
  const Pose& p = input().pose;
  return tr("%1 N max, stylus at (%2, %3, %4) mm")
      .arg(maxForceN(), 0, 'f', 1)
      .arg(p.position[0], 0, 'f', 1)
      .arg(p.position[1], 0, 'f', 1)
      .arg(p.position[2], 0, 'f', 1);
}

// --- servo thread --------------------------------------------------------------------------------

void HapticServoDevice::publishSample(const Pose& poseMm, uint32_t buttons) {
  samples_.write(Sample{poseMm, buttons});
  frames_.fetch_add(1, std::memory_order_relaxed);
}

Vec3 HapticServoDevice::servoForce() {
  const ForceCommand& c = force_.read();
  if (c.time == 0 || c.time < openedAt_.load(std::memory_order_acquire) ||
      faultState_.load(std::memory_order_acquire) != kNoFault) return {0, 0, 0};
  const auto age = std::chrono::steady_clock::now().time_since_epoch() - std::chrono::steady_clock::duration(c.time);
  if (age > std::chrono::milliseconds(kStaleForceMs)) return {0, 0, 0};
  // Clamped again here: the limit is the device's, whoever commanded the force.
  return clampForce(c.force, maxForceN());
}

void HapticServoDevice::reportFault(HapticFault fault, const QString& vendorDetail) {
  int expected = kNoFault;
  if (!faultState_.compare_exchange_strong(expected, kFaultWriting, std::memory_order_acq_rel)) return;
  faultText_ = faultMessage(fault, vendorDetail);
  faultState_.store(kFaultReady, std::memory_order_release);
}

// --- haptic thread -------------------------------------------------------------------------------

void HapticServoDevice::applyForce(const Vec3& forceN) {
  force_.write(ForceCommand{forceN, std::chrono::steady_clock::now().time_since_epoch().count()});
}

}  // namespace fivrs::devices
