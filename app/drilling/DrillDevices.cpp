#include "DrillDevices.h"

#include "DrillSession.h"
#include "devices/DeviceMonitor.h"
#include "devices/HapticDevice.h"
#include "devices/InputMixer.h"
#include "devices/KeyboardMouseDevice.h"

namespace fivrs {

DrillDevices::DrillDevices(DrillSession* session, QObject* keyTarget, QObject* parent)
    : QObject(parent),
      session_(session),
      keyboard_(new devices::KeyboardMouseDevice(this)),
      monitor_(new devices::DeviceMonitor({}, this)) {
  keyTarget->installEventFilter(keyboard_);
  session_->mixer()->addDevice(keyboard_);
  // Foot pedals, SpaceMice and haptic devices as they are plugged in (libusb hot-plug, or a
  // periodic scan where that is not available).
  connect(monitor_, &devices::DeviceMonitor::deviceAdded, this, [this](devices::InputDevice* d) {
    session_->mixer()->addDevice(d);
    if (auto* haptic = qobject_cast<devices::HapticDevice*>(d)) session_->setHapticDevice(haptic);
    emit deviceConnected(d);
  });
  monitor_->start();
}

}  // namespace fivrs
