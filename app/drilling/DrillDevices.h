#pragma once
// The devices of a drilling session, wired once for every front (the workstation's 3D view and
// fivrs-session's output): the keyboard on the widget that has focus, and the foot pedals,
// SpaceMice and haptic devices the monitor finds as they are plugged in, all feeding the
// session's mixer; a haptic device also renders the session's force.
#include <QObject>

namespace fivrs {

class DrillSession;
namespace devices {
class DeviceMonitor;
class HapticDevice;
class InputDevice;
class KeyboardMouseDevice;
}  // namespace devices

class DrillDevices : public QObject {
  Q_OBJECT
 public:
  // keyTarget: the object whose key events drive the drill (the 3D view's bridge widget): typing
  // elsewhere never moves it. The monitor starts at once.
  DrillDevices(DrillSession* session, QObject* keyTarget, QObject* parent = nullptr);

  devices::KeyboardMouseDevice* keyboard() const { return keyboard_; }
  devices::DeviceMonitor* monitor() const { return monitor_; }

 signals:
  // A device was plugged in and joined the session (after the keyboard, which is there from the start).
  void deviceConnected(fivrs::devices::InputDevice* device);

 private:
  void useSavedWorkspace(devices::HapticDevice* haptic);

  DrillSession* session_;
  devices::KeyboardMouseDevice* keyboard_;
  devices::DeviceMonitor* monitor_;
};

}  // namespace fivrs
