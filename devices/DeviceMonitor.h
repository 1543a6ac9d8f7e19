#pragma once
// Finds the input devices that come and go: libusb hotplug where available (plus a slow safety
// scan), otherwise enumeration every second (hidapi for SpaceMice and HID pedals, /dev/input/js*
// for joystick-API pedals). A known device that arrives is created (or reopened, if it was seen
// before); one whose node disappears is marked Disconnected, though its own failed read usually
// says so first. With no USB at all (containers, CI) it starts, finds nothing and stops cleanly.
#include <QList>
#include <QObject>
#include <QPointer>
#include <QSet>
#include <QStringList>
#include <QTimer>
#include <memory>

#include "JoystickPedal.h"

namespace fivrs::devices {

class UsbHotplug;

struct DeviceMonitorOptions {
  bool hid = true;
  bool joysticks = true;
  bool libusbHotplug = true;
  QString joystickDir = QStringLiteral("/dev/input");
  // A joystick is taken as a pedal when its name contains one of these (case-insensitive);
  // empty: every joystick. The mixer only arms a pedal it has seen released, so a gamepad
  // resting at mid-axis never starts the drill either way.
  QStringList joystickNameFilter;
  JoystickMapping joystickMapping;
  int pollIntervalMs = 1000;    // without hotplug
  int safetyScanMs = 5000;      // with hotplug (non-USB joysticks, missed events)
};

class DeviceMonitor : public QObject {
  Q_OBJECT
 public:
  explicit DeviceMonitor(const DeviceMonitorOptions& options = {}, QObject* parent = nullptr);
  ~DeviceMonitor() override;

  void start();
  void stop();
  bool isRunning() const { return running_; }
  bool hotplugActive() const;
  // "libusb hotplug" or "polling every 1 s (libusb could not start: ...)"
  const QString& backendDescription() const { return backend_; }

  // Every device found so far (owned by the monitor), connected or not.
  QList<InputDevice*> devices() const;

 public slots:
  // Enumerates now.
  void rescan();

 signals:
  void deviceAdded(fivrs::devices::InputDevice* device);
  void backendChanged(const QString& description);

 private:
  void scheduleRescan();
  void scanHid();
  void scanJoysticks();
  void markMissing();
  InputDevice* byId(const QString& id) const;
  void adopt(InputDevice* device);

  DeviceMonitorOptions options_;
  std::unique_ptr<UsbHotplug> hotplug_;
  QTimer scanTimer_;
  QTimer settleTimer_;
  QList<QPointer<InputDevice>> devices_;
  QSet<QString> ignoredJoysticks_;  // paths whose name did not pass the filter
  QString backend_;
  bool running_ = false;
};

}  // namespace fivrs::devices
