#pragma once
// The two stand-in vendor libraries (standin/) seen through one table, so each back-end test runs
// for OpenHaptics and for Force Dimension alike.
#include <QString>
#include <memory>

#include "devices/ForceDimensionDevice.h"
#include "devices/OpenHapticsDevice.h"
#include "standin/StandInControl.h"

namespace fivrs::devices::test {

struct StandIn {
  const char* name;
  QString library;
  void (*reset)();
  void (*setTrajectory)(const FivrsStandInSample*, int);
  void (*setStepped)(int);
  int (*step)(int);
  void (*injectError)(int, long long);
  void (*setOpenError)(int);
  void (*setModel)(double);
  long long (*frames)();
  int (*forces)(double*, int);
  int (*state)();
  std::unique_ptr<HapticServoDevice> (*open)(const QString& library, QString* error);
  int communicationError;  // the vendor's "communication lost" code
  int notCalibratedError;  // a frame error that means "calibrate", 0 if the vendor reports it otherwise
};

inline const StandIn& openHapticsStandIn() {
  static const StandIn s{"OpenHaptics",
                         QStringLiteral(FIVRS_STANDIN_HD),
                         fivrs_standin_hd_reset,
                         fivrs_standin_hd_set_trajectory,
                         fivrs_standin_hd_set_stepped,
                         fivrs_standin_hd_step,
                         fivrs_standin_hd_inject_error,
                         fivrs_standin_hd_set_open_error,
                         fivrs_standin_hd_set_model,
                         fivrs_standin_hd_frames,
                         fivrs_standin_hd_forces,
                         fivrs_standin_hd_state,
                         [](const QString& lib, QString* error) -> std::unique_ptr<HapticServoDevice> {
                           return OpenHapticsDevice::open(lib, error);
                         },
                         0x0302,  // HD_COMM_ERROR
                         0};
  return s;
}

inline const StandIn& forceDimensionStandIn() {
  static const StandIn s{"Force Dimension",
                         QStringLiteral(FIVRS_STANDIN_DHD),
                         fivrs_standin_dhd_reset,
                         fivrs_standin_dhd_set_trajectory,
                         fivrs_standin_dhd_set_stepped,
                         fivrs_standin_dhd_step,
                         fivrs_standin_dhd_inject_error,
                         fivrs_standin_dhd_set_open_error,
                         fivrs_standin_dhd_set_model,
                         fivrs_standin_dhd_frames,
                         fivrs_standin_dhd_forces,
                         fivrs_standin_dhd_state,
                         [](const QString& lib, QString* error) -> std::unique_ptr<HapticServoDevice> {
                           return ForceDimensionDevice::open(lib, error);
                         },
                         2,    // DHD_ERROR_COM
                         12};  // DHD_ERROR_DEVICE_NOT_READY
  return s;
}

}  // namespace fivrs::devices::test
