#include "SimulatedHapticDevice.h"

#include <cmath>

namespace fivrs::devices {

SimulatedHapticDevice::SimulatedHapticDevice(QObject* parent)
    : HapticDevice(QStringLiteral("haptic:simulated"), tr("Simulated haptic stylus"), parent) {
  plugIn();
}

void SimulatedHapticDevice::setStylusPose(const Pose& pose) {
  stylus_ = pose;
  if (isConnected()) mutableInput().pose = pose;
}

void SimulatedHapticDevice::setClutch(bool held) {
  clutch_ = held;
  if (isConnected()) mutableInput().clutch = held;
}

void SimulatedHapticDevice::setCameraButton(bool held) {
  camera_ = held;
  if (isConnected()) mutableInput().camera = held;
}

void SimulatedHapticDevice::setScript(Script script, bool realTime) {
  script_ = std::move(script);
  realTime_ = realTime;
  scriptTimeS_ = 0.0;
  clock_.start();
  runScript();
}

void SimulatedHapticDevice::advance(double dtS) {
  if (dtS > 0) scriptTimeS_ += dtS;
  runScript();
}

void SimulatedHapticDevice::poll() {
  if (realTime_ && script_) {
    scriptTimeS_ = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
    runScript();
  }
}

void SimulatedHapticDevice::runScript() {
  if (script_) setStylusPose(script_(scriptTimeS_));
}

void SimulatedHapticDevice::unplug(const QString& reason) {
  plugged_.store(false, std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(forceMutex_);
    lastForce_ = {0, 0, 0};  // a real device's amplifiers go quiet too
  }
  setConnection(ConnectionState::Disconnected, reason.isEmpty() ? tr("unplugged") : reason);
}

void SimulatedHapticDevice::plugIn() {
  plugged_.store(true, std::memory_order_relaxed);
  // Levels first: the mixer reads them while handling connectionChanged.
  mutableInput().pose = stylus_;
  mutableInput().clutch = clutch_;
  mutableInput().camera = camera_;
  setConnection(ConnectionState::Connected);
}

void SimulatedHapticDevice::applyForce(const Vec3& forceN) {
  if (!plugged_.load(std::memory_order_relaxed)) return;
  std::lock_guard<std::mutex> lock(forceMutex_);
  lastForce_ = forceN;
  forceCount_.fetch_add(1, std::memory_order_relaxed);
}

Vec3 SimulatedHapticDevice::lastForce() const {
  std::lock_guard<std::mutex> lock(forceMutex_);
  return lastForce_;
}

QString SimulatedHapticDevice::detail() const {
  const Vec3 f = lastForce();
  return tr("force %1 N").arg(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), 0, 'f', 2);
}

}  // namespace fivrs::devices
