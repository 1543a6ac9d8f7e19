#include "InputDevice.h"

namespace fivrs::devices {

const char* deviceKindName(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::Keyboard: return "Keyboard";
    case DeviceKind::SpaceMouse: return "SpaceMouse";
    case DeviceKind::FootPedal: return "Foot pedal";
    case DeviceKind::HapticDevice: return "Haptic device";
  }
  return "?";
}

const char* connectionStateName(ConnectionState state) {
  switch (state) {
    case ConnectionState::Connected: return "Connected";
    case ConnectionState::Disconnected: return "Disconnected";
    case ConnectionState::Error: return "Error";
  }
  return "?";
}

const char* deviceActionName(DeviceAction action) {
  switch (action) {
    case DeviceAction::DrillToggle: return "drill toggle";
    case DeviceAction::BurrNext: return "next burr";
    case DeviceAction::BurrPrevious: return "previous burr";
    case DeviceAction::BurrTypeToggle: return "burr type";
    case DeviceAction::IrrigationToggle: return "irrigation";
  }
  return "?";
}

InputDevice::InputDevice(QString id, QString displayName, DeviceKind kind, uint32_t capabilities,
                         QObject* parent)
    : QObject(parent), id_(std::move(id)), displayName_(std::move(displayName)), kind_(kind),
      capabilities_(capabilities) {}

void InputDevice::markDisconnected(const QString& reason) {
  setConnection(ConnectionState::Disconnected, reason);
}

bool InputDevice::reconnect(const QString&) { return isConnected(); }

void InputDevice::setConnection(ConnectionState state, const QString& message) {
  if (state != ConnectionState::Connected) {
    const MotionTarget target = input_.motionTarget;  // a setting, not a level
    input_ = InputState{};
    input_.motionTarget = target;
  }
  if (state == state_ && message == message_) return;
  state_ = state;
  message_ = message;
  emit connectionChanged(state_, message_);
}

}  // namespace fivrs::devices
