#pragma once
// One input device as the rest of the workstation sees it: a name, a kind, whether it is there,
// and what it contributes. Devices are polled (never blocking) by the mixer on the thread that
// owns them; each reports a disconnect through connectionChanged the moment it notices one.
#include <QObject>
#include <QString>

#include "DeviceTypes.h"

namespace fivrs::devices {

class InputDevice : public QObject {
  Q_OBJECT
 public:
  InputDevice(QString id, QString displayName, DeviceKind kind, uint32_t capabilities,
              QObject* parent = nullptr);

  // Stable identifier ("keyboard", "js:/dev/input/js0", "hid:256f:c635:<serial>").
  const QString& id() const { return id_; }
  const QString& displayName() const { return displayName_; }
  DeviceKind kind() const { return kind_; }
  uint32_t capabilities() const { return capabilities_; }
  bool has(Capability c) const { return (capabilities_ & c) != 0; }

  ConnectionState connectionState() const { return state_; }
  bool isConnected() const { return state_ == ConnectionState::Connected; }
  // Why the device is not connected ("permission denied", "unplugged"), or empty.
  const QString& statusMessage() const { return message_; }

  // Reads whatever arrived since the last call, without blocking, and notices disconnects.
  virtual void poll() {}
  // The device's current levels; all released/zero while it is not connected.
  const InputState& input() const { return input_; }
  // A one-off advance along the drill axis (mm, + towards the tip) since the last call.
  virtual double takeAxialStepMm() { return 0.0; }
  // A short line for the devices panel ("pedal 42 %", "/dev/input/js0").
  virtual QString detail() const { return {}; }
  // Why a pedal reads released whatever the foot does (its axis was never seen at rest), or empty.
  virtual QString notArmedReason() const { return {}; }

  // The device monitor saw the device leave: close what is open and report it.
  virtual void markDisconnected(const QString& reason);
  // The device monitor saw it come back (maybe under a new system path): try to open it again.
  virtual bool reconnect(const QString& path);

 signals:
  void connectionChanged(fivrs::devices::ConnectionState state, const QString& message);
  void actionRequested(fivrs::devices::DeviceAction action);

 protected:
  // Every state change goes through here; leaving Connected clears the levels so a stale pedal
  // depth or velocity can never outlive the device.
  void setConnection(ConnectionState state, const QString& message = {});
  InputState& mutableInput() { return input_; }
  void requestAction(DeviceAction action) { emit actionRequested(action); }
  void setDisplayName(const QString& name) { displayName_ = name; }

 private:
  QString id_;
  QString displayName_;
  DeviceKind kind_;
  uint32_t capabilities_;
  ConnectionState state_ = ConnectionState::Disconnected;
  QString message_;
  InputState input_;
};

}  // namespace fivrs::devices
