#pragma once
// Our own minimal declarations of the Force Dimension DHD API (omega.x, delta.x, sigma.x, and the
// Novint Falcon through Force Dimension's driver), so the build needs no SDK. Signatures and
// constant values are those of the vendor's public header dhdc.h (DHD SDK 3.x, as reproduced by
// open projects that use it, e.g. CHAI3D's and the forcedimension Python bindings): C linkage,
// device IDs as `char`, positions in metres, forces in newtons, negative returns for errors.
// Only what ForceDimensionDevice calls is declared; the functions are resolved from libdhd.so at
// run time (ForceDimensionApi::load). Private to devices/.
#include <memory>

#include "VendorLibrary.h"

namespace fivrs::devices::dhd {

// enum dhd_errors
constexpr int DHD_NO_ERROR = 0;
constexpr int DHD_ERROR = 1;
constexpr int DHD_ERROR_COM = 2;
constexpr int DHD_ERROR_DHC_BUSY = 3;
constexpr int DHD_ERROR_NO_DRIVER_FOUND = 4;
constexpr int DHD_ERROR_NO_DEVICE_FOUND = 5;
constexpr int DHD_ERROR_NOT_AVAILABLE = 6;
constexpr int DHD_ERROR_TIMEOUT = 7;
constexpr int DHD_ERROR_GEOMETRY = 8;
constexpr int DHD_ERROR_EXPERT_MODE_DISABLED = 9;
constexpr int DHD_ERROR_NOT_IMPLEMENTED = 10;
constexpr int DHD_ERROR_OUT_OF_MEMORY = 11;
constexpr int DHD_ERROR_DEVICE_NOT_READY = 12;
constexpr int DHD_ERROR_FILE_NOT_FOUND = 13;
constexpr int DHD_ERROR_CONFIGURATION = 14;
constexpr int DHD_ERROR_INVALID_INDEX = 15;
constexpr int DHD_ERROR_DEPRECATED = 16;
constexpr int DHD_ERROR_NULL_ARGUMENT = 17;
constexpr int DHD_ERROR_REDUNDANT_FAIL = 18;
constexpr int DHD_ERROR_NOT_ENABLED = 19;
constexpr int DHD_ERROR_DEVICE_IN_USE = 20;

// Device types (dhdGetSystemType).
constexpr int DHD_DEVICE_NONE = 0;
constexpr int DHD_DEVICE_OMEGA = 32;  // deprecated
constexpr int DHD_DEVICE_OMEGA3 = 33;
constexpr int DHD_DEVICE_OMEGA33 = 34;
constexpr int DHD_DEVICE_OMEGA331 = 35;
constexpr int DHD_DEVICE_OMEGA33_LEFT = 36;
constexpr int DHD_DEVICE_OMEGA331_LEFT = 37;
constexpr int DHD_DEVICE_3DOF = 31;  // deprecated delta
constexpr int DHD_DEVICE_FALCON = 60;
constexpr int DHD_DEVICE_6DOF = 61;  // deprecated delta
constexpr int DHD_DEVICE_6DOF_500 = 62;
constexpr int DHD_DEVICE_DELTA3 = 63;
constexpr int DHD_DEVICE_DELTA6 = 64;
constexpr int DHD_DEVICE_SIGMA331 = 104;
constexpr int DHD_DEVICE_SIGMA331_LEFT = 105;

constexpr unsigned char DHD_ON = 1;
constexpr unsigned char DHD_OFF = 0;
constexpr int DHD_MOTOR_SATURATED = 2;  // a positive, non-error return of the force calls
constexpr char kCurrentDevice = -1;     // "the current device" as every call's default ID

}  // namespace fivrs::devices::dhd

namespace fivrs::devices {

// The DHD functions ForceDimensionDevice uses, resolved from the loaded library.
struct ForceDimensionApi {
  int (*dhdOpen)() = nullptr;
  int (*dhdClose)(char id) = nullptr;
  int (*dhdGetDeviceID)() = nullptr;
  int (*dhdGetSystemType)(char id) = nullptr;
  const char* (*dhdGetSystemName)(char id) = nullptr;  // optional (SDK 3.2 and later)
  int (*dhdEnableForce)(unsigned char on, char id) = nullptr;
  int (*dhdGetPosition)(double* px, double* py, double* pz, char id) = nullptr;
  int (*dhdGetOrientationFrame)(double matrix[3][3], char id) = nullptr;
  unsigned int (*dhdGetButtonMask)(char id) = nullptr;
  int (*dhdSetForce)(double fx, double fy, double fz, char id) = nullptr;
  const char* (*dhdErrorGetLastStr)() = nullptr;
  int (*dhdErrorGetLast)() = nullptr;      // optional: SDK 3.5 and later ...
  int* (*dhdErrnoLocation)() = nullptr;    // ... or the older thread-local errno

  std::shared_ptr<VendorLibrary> library;

  static constexpr const char* kEnvironmentVariable = "FIVRS_DHD_LIBRARY";
  static constexpr const char* kDefaultLibrary = "libdhd.so";
  static std::shared_ptr<const ForceDimensionApi> load(const QString& path, QString* error);
  // The calling thread's last DHD error code (DHD_ERROR when the library cannot say).
  int lastError() const;
  // "DHD_ERROR_COM (2): <the library's text>" for the calling thread's last error.
  QString describeLastError() const;
};

}  // namespace fivrs::devices
