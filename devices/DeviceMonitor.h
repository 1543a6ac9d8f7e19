#pragma once
// Finds the input devices that come and go: libusb hotplug where available (plus a slow safety
// scan), otherwise enumeration every second (hidapi for SpaceMice and HID pedals, /dev/input/js*
// for joystick-API pedals). A joystick is a pedal only when its USB IDs are a known pedal's
// (findKnownJoystickPedal) or the user chose "Use as pedal" for it (PedalSettings); gamepads and a
// SpaceMouse seen through the joystick API are listed as unused joysticks and never opened. A known device that arrives is created (or reopened, if it was seen
// before); one whose node disappears is marked Disconnected, though its own failed read usually
// says so first. With no USB at all (containers, CI) it starts, finds nothing and stops cleanly.
// Haptic devices come through their vendors' libraries (OpenHaptics, Force Dimension DHD): a back-end
// whose library loads and whose device opens is created; one that fails again (an error, a lost
// cable) is reopened on a later scan.
#include <QElapsedTimer>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QStringList>
#include <QTimer>
#include <memory>
#include <optional>

#include <QMap>

#include "JoystickIds.h"
#include "JoystickPedal.h"

namespace fivrs::devices {

class UsbHotplug;

struct DeviceMonitorOptions {
  bool hid = true;
  bool joysticks = true;
  bool libusbHotplug = true;
  QString joystickDir = QStringLiteral("/dev/input");
  // Where the joysticks' names and USB IDs are read (<sysfsRoot>/class/input/jsN/device/...).
  QString sysfsRoot = QStringLiteral("/sys");
  // The mapping a joystick pedal starts from (a known pedal's speed axis and the user's saved
  // calibration, read from QSettings through PedalSettings, go on top).
  JoystickMapping joystickMapping;
  int pollIntervalMs = 1000;    // without hotplug
  int safetyScanMs = 5000;      // with hotplug (non-USB joysticks, missed events)
  // Haptic devices through their vendors' libraries, loaded at run time (no SDK at build time).
  // Empty paths: FIVRS_HD_LIBRARY / FIVRS_DHD_LIBRARY, else libHD.so / libdhd.so.
  bool haptics = true;
  QString openHapticsLibrary;
  QString forceDimensionLibrary;
  // Opening a vendor device can take a while: the periodic scans try at most this often (start(),
  // a USB change and rescan() always try).
  int hapticScanMs = 5000;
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
  // Joysticks plugged in that are not used as pedals (not a known pedal, not assigned), by node.
  QList<JoystickIdentity> unusedJoysticks() const { return unused_.values(); }
  // The user's "Use as pedal" for an unused joystick: saved for that device (PedalSettings) and
  // adopted at once. False, with the reason, when `node` is not an unused joystick (any more).
  bool useJoystickAsPedal(const QString& node, QString* error = nullptr);
  // The reverse, for a joystick the user assigned: forgotten, closed (the mixer stops the drill as
  // for an unplug), destroyed, and listed as unused again. A known pedal is always a pedal: false.
  bool stopUsingAsPedal(JoystickPedal* pedal, QString* error = nullptr);
  // Whether `pedal` is a pedal only because the user assigned it.
  static bool isAssigned(const JoystickPedal& pedal);
  // One line per haptic back-end: its device's name, or why there is none ("The OpenHaptics
  // library 'libHD.so' could not be loaded ... set FIVRS_HD_LIBRARY ...").
  QStringList hapticStatus() const { return hapticStatus_; }

 public slots:
  // Enumerates now.
  void rescan();

 signals:
  void deviceAdded(fivrs::devices::InputDevice* device);
  void backendChanged(const QString& description);
  void hapticStatusChanged(const QStringList& lines);
  void unusedJoysticksChanged();

 private:
  void scheduleRescan();
  void periodicScan();
  void scan(bool haptics);
  void scanHaptics();
  void scanHid();
  void scanJoysticks();
  void markMissing();
  std::optional<JoystickMapping> pedalMapping(const JoystickIdentity& identity) const;
  InputDevice* byId(const QString& id) const;
  void adopt(InputDevice* device);

  DeviceMonitorOptions options_;
  std::unique_ptr<UsbHotplug> hotplug_;
  QTimer scanTimer_;
  QTimer settleTimer_;
  QList<QPointer<InputDevice>> devices_;
  QMap<QString, JoystickIdentity> unused_;  // joystick nodes that are not pedals
  QString backend_;
  QStringList hapticStatus_;
  QElapsedTimer hapticClock_;
  bool running_ = false;
};

}  // namespace fivrs::devices
