#pragma once
// A Force Dimension device (omega.x, delta.x, sigma.x; the Falcon through Force Dimension's
// driver) through the DHD API (libdhd.so, loaded at run time): dhdOpen, forces enabled, and a
// servo thread of our own at 1 kHz that reads position, orientation frame and buttons and renders
// the newest force with dhdSetForce. A failing call stops the loop and puts the device in the
// Error state with what to do. The device frame is DHD's: x towards the user, y right, z up;
// positions are converted from metres to mm. DHD does not report a maximum force, so it comes from
// the model's data sheet (the table in ForceDimensionDevice.cpp), conservatively for unknown ones.
//
// Tested against the stand-in libdhd.so of tests/devices/standin only. What only a real device
// exercises: the vendor's libdhd.so under these declarations (and dhdErrnoLocation on SDKs without
// dhdErrorGetLast); dhdOpen, the system types and the limits table; a device without a wrist
// (omega.3, delta.3, Falcon), where dhdGetOrientationFrame may fail and the stylus is taken as
// pointing up (the stand-in always reports a frame); our 1 kHz thread against real USB round
// trips (no real-time priority is asked for); DHD_ERROR_DEVICE_NOT_READY meaning "not initialised"
// after power-up, DHD_ERROR_COM / _TIMEOUT on a pulled cable; the omega's force button (forces
// stay off until it is pressed: not handled); the default mapping's feel and the rendered force.
#include <memory>
#include <thread>

#include "ForceDimensionApi.h"
#include "HapticServoDevice.h"

namespace fivrs::devices {

class ForceDimensionDevice : public HapticServoDevice {
  Q_OBJECT
 public:
  static std::unique_ptr<ForceDimensionDevice> open(const QString& libraryPath, QString* error,
                                                    QObject* parent = nullptr);
  ~ForceDimensionDevice() override;

  HapticWorkspace defaultWorkspace() const override { return devices::defaultWorkspace(HapticFrame::ForceDimension); }
  QString workspaceKey() const override { return QStringLiteral("forcedimension"); }

  struct ModelLimits {
    const char* name;
    double maxForceN;
    double maxStiffnessNPerMm;
  };
  static ModelLimits limitsFor(int systemType);

 protected:
  bool openDevice(QString* error) override;
  void closeDevice() override;

 private:
  ForceDimensionDevice(std::shared_ptr<const ForceDimensionApi> api, QObject* parent);
  void servoLoop();
  bool servoFrame();  // false once a fault was reported

  std::shared_ptr<const ForceDimensionApi> api_;
  int id_ = -1;
  bool hasOrientation_ = true;
  std::thread thread_;
  std::atomic<bool> running_{false};
};

}  // namespace fivrs::devices
