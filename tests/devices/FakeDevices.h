#pragma once
// Test doubles: an InputDevice whose levels and connection the test sets directly.
#include "devices/InputDevice.h"

namespace fivrs::devices::test {

class FakeDevice : public InputDevice {
 public:
  FakeDevice(const QString& id, DeviceKind kind, uint32_t caps, QObject* parent = nullptr)
      : InputDevice(id, id, kind, caps, parent) {
    setConnection(ConnectionState::Connected);
  }
  void plug() { setConnection(ConnectionState::Connected); }
  void unplug(const QString& why = QStringLiteral("unplugged")) { setConnection(ConnectionState::Disconnected, why); }
  void fail(const QString& why) { setConnection(ConnectionState::Error, why); }
  void setPedal(double v) { if (isConnected()) mutableInput().pedal = v; }
  void setClutch(bool c) { if (isConnected()) mutableInput().clutch = c; }
  void setVelocity(const Vec3& v, const Vec3& w, MotionTarget target = MotionTarget::Drill) {
    mutableInput().motionTarget = target;
    if (!isConnected()) return;
    mutableInput().translationMmPerS = v;
    mutableInput().rotationRadPerS = w;
  }
  void press(DeviceAction a) { requestAction(a); }
  int polls = 0;
  void poll() override { ++polls; }
};

inline FakeDevice* makePedal(QObject* parent, const QString& id = QStringLiteral("pedal")) {
  return new FakeDevice(id, DeviceKind::FootPedal, kPedal | kClutch, parent);
}

}  // namespace fivrs::devices::test
