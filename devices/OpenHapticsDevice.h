#pragma once
// A 3D Systems Touch / Touch X / Phantom through the OpenHaptics HD API (libHD.so, loaded at run
// time): hdInitDevice(HD_DEFAULT_DEVICE), forces enabled, and an asynchronous callback on HD's own
// scheduler thread (1 kHz) that reads the stylus transform and buttons and renders the newest
// force. HD errors and a calibration that needs the inkwell stop the loop and put the device in
// the Error state with what to do. The device frame is HD's: x right, y up, z towards the user, mm.
//
// Tested against the stand-in libHD.so of tests/devices/standin only. What only a real Touch
// exercises: that the vendor's libHD.so resolves under these declarations (HDErrorInfo returned by
// value, HDSchedulerHandle as unsigned long); hdInitDevice on a configured device and the values it
// reports (model string, HD_NOMINAL_MAX_FORCE / _STIFFNESS, HD_CALIBRATION_STYLE); the callback on
// HD's own scheduler thread and its rate; the stylus orientation in HD_CURRENT_TRANSFORM (which
// stylus axis becomes the drill axis) and the default mapping's feel; which error codes a pulled
// cable, warm motors or a fault really raise, and what hdCheckCalibration says out of the inkwell;
// hdUpdateCalibration; reopening (hdDisableDevice, then hdInitDevice and the scheduler again) in one
// process; the force direction and magnitude as felt.
#include <memory>

#include "HapticServoDevice.h"
#include "OpenHapticsApi.h"

namespace fivrs::devices {

class OpenHapticsDevice : public HapticServoDevice {
  Q_OBJECT
 public:
  // Loads the library at `libraryPath` and opens the default device. Null, with *error saying what
  // failed and what to do, when the library, one of its functions or the device is missing.
  static std::unique_ptr<OpenHapticsDevice> open(const QString& libraryPath, QString* error,
                                                 QObject* parent = nullptr);
  ~OpenHapticsDevice() override;

  HapticWorkspace defaultWorkspace() const override { return devices::defaultWorkspace(HapticFrame::OpenHaptics); }
  QString workspaceKey() const override { return QStringLiteral("openhaptics"); }

 protected:
  bool openDevice(QString* error) override;
  void closeDevice() override;

 private:
  OpenHapticsDevice(std::shared_ptr<const OpenHapticsApi> api, QObject* parent);
  static hd::HDCallbackCode servoCallback(void* self);
  hd::HDCallbackCode servo();
  // The pending HD error, if any, as a fault; false when there is none.
  bool takeError(HapticFault* fault, QString* detail) const;
  void clearErrors() const;

  std::shared_ptr<const OpenHapticsApi> api_;
  hd::HHD handle_ = hd::HD_INVALID_HANDLE;
  hd::HDSchedulerHandle callback_ = 0;
  bool scheduled_ = false;
  bool schedulerRunning_ = false;
  hd::HDint calibrationStyle_ = 0;
  std::atomic<bool> stopping_{false};
};

}  // namespace fivrs::devices
